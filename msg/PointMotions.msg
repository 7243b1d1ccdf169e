# Responses at the hull file's points and the seakeeping criteria at the present condition, in the
# present sea state (docs/reference/OPERABILITY.md). Published latched on point_motions after every motion
# prediction, before the operability polar is (re)computed; never contains NaN.
#
# header.frame_id: the node's ~frame_id (REP 103 body frame). Point responses are in body axes
# (x forward, y port, z up); accelerations are kinematic (no gravity component). Relative motion =
# undisturbed incident wave elevation at the point minus its vertical motion (no diffraction,
# radiation or bow swell-up).
std_msgs/Header header
string method                 # the registered method computed with (one of the node's ~methods)
float64 speed                 # U [m/s] along the track
float64 drift_angle           # beta [rad], > 0 moving towards port
float64 heading               # ship ENU yaw [rad]
float64 wave_heading          # mu [rad] of the sea's mean direction relative to body +x (pi = head seas)
SeaState sea_state            # the sea state used (mean_direction ENU, towards)
float64 duration              # [s] for the most probable maxima

string[] point_names
float64[] point_x             # [m] from the AP, forward (hull-input frame)
float64[] point_y             # [m] to port
float64[] point_z             # [m] above the base line
bool[] point_assumed          # position assumed, not ship data
# Per point (same order as point_names):
float64[] rms_displacement_x      # [m]
float64[] rms_displacement_y      # [m]
float64[] rms_displacement_z      # [m]
float64[] rms_velocity_x          # [m/s]
float64[] rms_velocity_y          # [m/s]
float64[] rms_velocity_z          # [m/s]
float64[] rms_acceleration_x      # [m/s^2]
float64[] rms_acceleration_y      # [m/s^2]
float64[] rms_acceleration_z      # [m/s^2]
float64[] rms_relative_motion     # [m]
float64[] rms_relative_velocity   # [m/s]
float64[] rms_specific_force_y    # a_y + g roll, what a ship-fixed accelerometer senses [m/s^2]
float64[] significant_acceleration_z      # 2 sqrt(m0) [m/s^2]
float64[] zero_crossing_period_acceleration_z  # mean zero up-crossing period (encounter) [s]; 0 if undefined
float64[] max_acceleration_z      # most probable maximum in `duration` (Rayleigh) [m/s^2]
float64[] significant_relative_motion     # 2 sqrt(m0) [m]
float64[] max_relative_motion     # most probable maximum in `duration` [m]

float64 rms_roll              # [rad] at G
float64 rms_pitch             # [rad]
CriterionStatus[] criteria    # the node's criteria at the present condition
float64 worst_ratio           # largest criteria[].ratio [-]
string worst_criterion        # its name
