# Defaults of drift_seakeeping_node (loaded into the node's private namespace by
# launch/drift_seakeeping.launch, next to the hull file). Units: SI, angles in rad; directions
# and headings are ENU yaw angles (counter-clockwise from east). docs/reference/ROS_INTERFACE.md has the
# full parameter table.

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
# the strip markers are in frame_id (default: base_frame) with the origin at G.
tf_rate: 20.0                    # [Hz] heading look-ups with heading_source tf
hull:
  name: box barge
  length_between_perpendiculars: 100
  draft: 5
  sections:
    - {x: 0, y: [0, 10, 10], z: [0, 0, 10]}
    - {x: 100, y: [0, 10, 10], z: [0, 0, 10]}
mass:
  # displacement omitted: rho V = 1025 kg/m3 x 10 000 m3 = 1.025e7 kg
  lcg: 50.0                  # m from the aft end
  kg: 5.0                    # m above the base line: GM_T = 2.5 + 6.667 - 5 = 4.167 m
  radii_of_gyration: {roll: 7.0, pitch: 25.0, yaw: 26.0}   # m, about G (0.35 B, 0.25 L, 0.26 L)
water:
  density: 1025.0
  gravity: 9.81
model:
  formulation:
    roll_damping: {model: fraction_of_critical, fraction_of_critical: 0.05}
