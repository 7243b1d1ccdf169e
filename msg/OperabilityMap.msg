# Operability polar for the present sea state and drift angle (docs/reference/OPERABILITY.md section 4).
# Latched on operability: recomputed when the sea state or the drift angle crosses its threshold
# (the polar does not depend on the heading or the speed, which are its axes); a heading or speed
# change re-publishes it at once with the new present cell. Never contains NaN.
std_msgs/Header header
string method                 # the registered method computed with (one of the node's ~methods)
float64 drift_angle           # beta [rad] held over the grid
SeaState sea_state            # mean_direction ENU (towards); the grid headings are relative to it
float64[] headings            # mu [rad], relative wave heading of each grid row (pi = head seas)
float64[] speeds              # U [m/s] of each grid column
string[] criterion_names
string[] criterion_points     # "" for motions at G
float64[] limits              # per criterion, SI (m/s^2, rad, probability)
float64[] ratios              # value/limit [-], row-major [heading][speed][criterion]
float64[] worst_ratio         # [heading][speed]
int32[] worst_criterion       # index into criterion_names, [heading][speed]
bool[] operable               # worst_ratio <= 1, [heading][speed]
bool[] uncertain              # [heading][speed]: the verdict flips inside the drift effect's
                              # uncertainty band (docs/reference/OPERABILITY.md); empty unless asked for
                              # (~publish_spread for the topic, mark_uncertain for the service)
# Present condition (the node's inputs; filled by the node, not by the service)
int32 present_heading_index   # nearest grid heading to the present mu (-1: not applicable)
int32 present_speed_index     # nearest grid speed (-1: not applicable)
bool present_operable         # the present cell is operable
float64[] sector_first        # operable heading sectors at the present speed: first mu [rad]
float64[] sector_last         #   ... and last mu [rad], counter-clockwise from first
