# Defaults of drift_seakeeping_node (loaded into the node's private namespace by
# launch/drift_seakeeping.launch, next to the hull file). Units: SI, angles in rad; directions
# and headings are ENU yaw angles (counter-clockwise from east). docs/reference/ROS_INTERFACE.md has the
# full parameter table.

# Method of the topic predictions and of service requests with an empty method.
method: asm                      # a registered method: drift_seakeeping_cli methods lists them

# Wave frequencies of the published RAOs, omega [rad/s]: a list, or {min, max, step}.
wave_frequencies: {min: 0.2, max: 1.6, step: 0.035}

# Speed through the water along the track [m/s], used until a message arrives on `speed`.
speed: 5.0
# Ship heading (ENU yaw of the body x axis) [rad] until a heading arrives (topic or tf).
initial_heading: 0.0

# Sea state for the significant amplitudes (replaced by messages on `sea_state`).
# mean_direction is where the waves travel TOWARDS, ENU: pi = towards west, so with
# initial_heading 0 (bow to the east) the ship starts in head seas (mu = pi).
sea_state:
  significant_wave_height: 3.0   # Hs [m]
  peak_period: 10.0              # Tp [s]
  mean_direction: 3.141592653589793
  spectrum: jonswap              # jonswap or pierson_moskowitz
  jonswap_gamma: 3.3             # [-]
  spreading_exponent: 0.0        # cos^(2s) spreading [-]; 0 = long-crested
spectral_frequencies: 60         # quadrature frequencies over the spectrum
spectral_directions: 9           # quadrature directions (only when spreading_exponent > 0)

# A new prediction is computed when an input moves by more than its threshold since the last one
# (a new sea_state message always triggers).
drift_angle_threshold: 0.0034906585039886592   # [rad] = 0.2 deg
heading_threshold: 0.017453292519943295        # [rad] = 1 deg
speed_threshold: 0.1                           # [m/s]

# RAOs that took longer than this [s] (new sections had to be solved) are published at once,
# before the sea-state integration (has_significant: false), then the complete message. Normally a
# change gives one complete message (cold ~50 ms, warm ~5 ms for the S-175); 0 = RAOs always first.
early_publication_time: 0.1

# Model: strips along the track and worker threads of the section solver.
strip_count: 30
threads: 2

# Frames: with heading_source tf the heading is the yaw of base_frame in world_frame; outputs and
# the strip markers are in frame_id (default: base_frame) with the origin at G. The launch file
# keeps these unless its arguments of the same names are given.
heading_source: topic            # topic (std_msgs/Float64 on heading) or tf
world_frame: map
base_frame: base_link
# frame_id: base_link            # default: base_frame
tf_rate: 20.0                    # [Hz] heading look-ups with heading_source tf

# Limits and health (docs/reference/ROS_INTERFACE.md): frequencies per service request, /diagnostics WARN
# when an input change waits longer than max_prediction_age [s] for its prediction or a
# computation runs longer than computation_budget [s]; master_check_period [s] of the master
# watchdog (re-registration after a master restart).
max_request_frequencies: 1000
max_prediction_age: 5.0
computation_budget: 2.0
master_check_period: 1.0

# Operability (with the hull file's points and criteria): at most one polar starts per
# polar_period [s]; the sea-state and drift changes in between are coalesced (0: after every change).
polar_period: 10.0

# Sea state of the predictions and the polar: parameter (sea_state above, replaced by sea_state
# messages and run-time changes), topic (sea_state messages only) or estimated (the on-line
# estimate from the imu topic, docs/reference/ROS_INTERFACE.md "Sea state estimated from the
# ship's motions"). The estimate's settings, with their defaults:
sea_state_source: parameter
# sea_state_estimation:
#   enabled: false               # publish sea_state_estimate without using it
#   imu_point: ""                # a name of points (body axes); empty: the IMU's pose from tf
#   window: 1200.0               # [s] sliding window
#   period: 60.0                 # [s] between estimates
#   max_heading_change: 0.17453292519943295   # [rad] = 10 deg in a window, else non_stationary
#   max_speed_change: 1.0        # [m/s] in a window, else non_stationary
#   tail_exponent: 5.0           # omega^-p above the band the motions observe; 0: the prior's tail
#   quiet_channel_floor: 0.01    # a quiet channel is weighted as this share of its isotropic-sea variance
#   parametric_fit: false        # also publish the JONSWAP cos-2s fit (parametric_* fields)
