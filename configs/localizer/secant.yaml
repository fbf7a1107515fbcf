# The paper's combined method (Sec. V): IMU-aided CSM every frame; at key frames (every
# keyframe_distance_m travelled) the secant-slope match of the scan's wires against the map's
# reconstructed wires (Sec. IV) corrects position and yaw. Keys below secant: and secant_scan:
# are this method's; the rest are imu_csm's (see imu_csm.yaml). Every key is optional.
keyframe_distance_m: 10.0
secant:
  gate_m: 3.0                  # scan points this close to a map wire belong to it
  end_margin_m: 10.0           # ... unless within this of the curve's ends (tower steel)
  propagation_distance_m: 60.0 # T_distance (Sec. IV-A): largest gap within one line
  endpoint_radius_m: 2.0       # neighbours averaged into a secant end point
  min_points: 4
  min_length_m: 30.0           # shortest usable secant (horizontal)
  error_threshold_rad: 1.0e-6  # E_T of the bisection on Eq. (11)
  max_iterations: 64
  min_yaw_extent_m: 30.0       # lines this long also correct the yaw
  max_translation_m: 3.0       # a larger correction counts as a failed match
  max_yaw_deg: 2.0
secant_scan:
  max_range_m: 100.0
  voxel_m: 0.0
csm:
  resolution_m: 0.4       # grid cell and translation step
  blur_sigma_m: 0.4       # Gaussian blur of the occupancy likelihood
  window_xy_m: 3.0        # search half-width
  window_z_m: 1.0
  window_yaw_deg: 1.0     # around the gyro-predicted yaw
  yaw_step_deg: 0.0       # 0: the step that moves the farthest point by one cell
  branch_depth: 3         # max grids up to 2^3 cells
  search_voxel_m: 0.8     # scan voxel for the lattice search (refinement uses all points)
  branch_and_bound: true  # false: exhaustive search (same result)
  refine: false           # sub-cell Gauss-Newton refinement (pulls sparse wire samples back)
  refine_yaw: false       # trust the gyro yaw (ring data bias the refinement to zero motion)
  refine_structure_radius_m: 6.0  # wire samples drawn out along their line (and line/plane
                                  # residuals in the refinement); 0: point-to-point
  prior_weight_per_m2: 1.0        # motion prior: normalized score lost per m^2 off the prediction
  prior_weight_per_deg2: 1.0      # same per deg^2 of yaw (lattice search)
motion:
  use_imu: true           # gyro prediction + deskewing, accel tilt correction
  tilt_gain: 0.00002     # 250 s: forward acceleration tilts the apparent vertical
  tilt_accel_tolerance_mps2: 0.5
  deskew: true
  velocity_smoothing: 0.5       # (constant-velocity prediction only)
  accel_velocity: true          # velocity propagated by the accelerometer, gravity removed with
                                # the gyro attitude
  accel_velocity_gain: 0.02     # share of each correction's position residual fed to the velocity
scan:
  min_range_m: 1.0
  max_range_m: 60.0
  voxel_m: 0.4
  max_points: 20000
  min_points: 20
reference_scans: 1        # previous scans in the likelihood grid
degraded_score: 0.2
