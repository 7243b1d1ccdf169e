# One seakeeping criterion evaluated in a sea state (docs/reference/OPERABILITY.md section 3).
string name       # e.g. "vertical_acceleration_bridge" (NORDFORSK 1987 defaults) or the hull file's name
string point      # point name ("" for motions at G: roll, pitch)
float64 value     # SI: RMS acceleration [m/s^2], RMS angle [rad], probability per cycle [-]
float64 limit     # same unit as value, > 0
float64 ratio     # value / limit [-]; > 1 = exceeded
