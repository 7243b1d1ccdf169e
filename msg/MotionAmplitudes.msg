# Predicted wave-induced motions (response amplitude operators) of the drifting ship.
# Published latched on motion_amplitudes whenever an input changes by more than its threshold;
# never contains NaN or infinity (an invalid result is reported on /diagnostics instead).
#
# header.stamp: stamp of the input that triggered this prediction (receipt time for
#   std_msgs/Float64 inputs, the transform stamp with heading from tf, SeaState header.stamp,
#   the Odometry / TwistStamped header.stamp with ~navigation_input),
#   or of the latest input folded into it while it waited (a flood is coalesced).
# header.frame_id: the node's ~frame_id, a REP 103 body frame (x forward, y port, z up); the
#   motions are those of the centre of gravity G.
# Translations are per metre of wave amplitude [m/m], rotations [rad/m]. Phases [rad] are
# relative to the incident wave elevation above G, time factor exp(+i omega_e t); a positive
# phase means the motion leads the wave. Heave is positive up, roll positive starboard down,
# pitch positive bow down, yaw positive bow to port (right-handed about x, y, z).
std_msgs/Header header
string method                     # the registered method computed with (one of the node's ~methods)
string model_options              # hash of the model options the numbers were computed with (docs/reference/MODEL_OPTIONS.md)

# Inputs this prediction was computed for
float64 speed                     # U [m/s] speed through the water along the track, U = sqrt(u^2 + v^2)
float64 drift_angle               # beta [rad] = atan2(v, u); positive when the ship moves towards port
float64 heading                   # [rad] ship heading, ENU yaw of the body x axis (CCW from east)
float64 wave_heading              # mu [rad] relative wave heading = wrap(sea_state.mean_direction - heading):
                                  # from body +x to the wave travel direction, counter-clockwise;
                                  # pi = head seas, 0 = following, pi/2 = waves travelling towards port

float64[] wave_frequencies        # omega [rad/s], the node's ~wave_frequencies
float64[] encounter_frequencies   # omega_e [rad/s] of the method, signed (< 0: overtaking waves)
bool[] near_zero_encounter        # per frequency: |omega_e| below the reliable limit (values less reliable)
bool[] roll_damping_not_converged # per frequency: the Ikeda roll-amplitude iteration did not converge (last estimate used)

float64[] sway_amplitude          # |xi2| per metre of wave amplitude [m/m]
float64[] sway_phase              # [rad]
float64[] heave_amplitude         # |xi3| [m/m]
float64[] heave_phase             # [rad]
float64[] roll_amplitude          # |xi4| [rad/m]
float64[] roll_phase              # [rad]
float64[] pitch_amplitude         # |xi5| [rad/m]
float64[] pitch_phase             # [rad]
float64[] yaw_amplitude           # |xi6| [rad/m]
float64[] yaw_phase               # [rad]
float64[] surge_amplitude         # |xi1| [m/m], surge positive forward; empty unless the model has the surge mode
                                  # (~model formulation.surge: slender_body, docs/theory/SURGE.md)
float64[] surge_phase             # [rad]; empty likewise

# The model's uncertainty band of the drift effect (docs/theory/DRIFT_METHODS.md, "The uncertainty
# band"): per frequency the smallest and the largest amplitude [m/m, rad/m] over this prediction
# and the model variants (asm consistent, asm with the speed-squared roll terms, drift_correction
# coupled). Empty unless ~publish_spread is true; without drift they equal the amplitudes.
float64[] sway_amplitude_min
float64[] sway_amplitude_max
float64[] heave_amplitude_min
float64[] heave_amplitude_max
float64[] roll_amplitude_min
float64[] roll_amplitude_max
float64[] pitch_amplitude_min
float64[] pitch_amplitude_max
float64[] yaw_amplitude_min
float64[] yaw_amplitude_max

# Significant single amplitudes 2 sqrt(m0) (half the significant double amplitude) in the
# current sea state, integrated over the sea state's own frequency range (not only over
# wave_frequencies) and over its directions when short-crested.
SeaState sea_state                # the sea state used (mean_direction ENU, towards; header.stamp: its estimate time)
bool has_significant              # false: early RAO-only publication after a slow (cold) solve;
                                  # significant_* are 0 and the complete message follows
float64 significant_sway          # [m]
float64 significant_heave         # [m]
float64 significant_roll          # [rad]
float64 significant_pitch         # [rad]
float64 significant_yaw           # [rad]

# Navigation inputs of this prediction (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack")
string velocity_source            # "topics" (Float64 drift_angle, heading, speed), "odometry" or "twist"
time velocity_stamp               # stamp of the velocity used: Odometry / TwistStamped header.stamp, or the
                                  # receipt time of the speed topic (0: the ~speed parameter)
time heading_stamp                # stamp of the heading used: Odometry header.stamp, the tf transform's
                                  # stamp, or the receipt time of the heading topic (0: ~initial_heading)
bool current_applied              # true: a water current was subtracted; speed and drift_angle are
                                  # through the water, else over ground (navigation inputs)
time current_stamp                # header.stamp of the current used (0 when none)
float64 current_east              # [m/s] ENU east component of the subtracted water velocity (towards)
float64 current_north             # [m/s] ENU north component
float64 speed_over_ground         # [m/s] sqrt(u^2 + v^2) of the navigation velocity before the current
                                  # and the low-pass (0 with the Float64 topics)
bool low_speed                    # speed below ~low_speed_guard: drift_angle is undefined and held at
                                  # the last valid value (0 before any)
bool[] outside_validity           # per frequency: the method is outside its documented validity
                                  # (each method's limits: docs/theory/DRIFT_METHODS.md, "Which method to use")
