# IMU-aided CSM: the gyro predicts the motion, the IMU attitude gives roll/pitch, CSM searches
# around the prediction. Every key is optional; these are the defaults.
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
  bias:                   # the IMU's biases (localizer/include/spanbench/localizer/imu_bias.hpp)
    static_init: true     # static alignment over the start hold (LocalizerInit::still_s)
    min_still_s: 1.0      # shorter holds are not used (FAST-LIO2: 10 scans)
    still_spread_ratio: 3.0       # refused when a sample spread exceeds this x the noise model's
    online: true          # gyro-bias Kalman filter on the fits' rotation against the gyro
    gyro_noise_density: 1.6968e-4 # ADIS16448 (configs/imus/adis16448.yaml)
    gyro_random_walk: 1.9393e-5   # the bias drift: steady-state time constant ~200 s
    accel_noise_density: 2.0e-3
    turn_on_sigma_dps: 0.2        # prior without an alignment
    rotation_noise_deg: 0.11   # a CSM yaw: lattice step 0.38 deg / sqrt(12)
    gate_sigma: 3.0
scan:
  min_range_m: 1.0
  max_range_m: 60.0
  voxel_m: 0.4
  max_points: 20000
  min_points: 20
reference_scans: 1        # previous scans in the likelihood grid
degraded_score: 0.2
integrity:                # status from fitness and degeneracy (localizer/src/degeneracy.hpp)
  structure_radius_m: 6.0 # the previous scan's neighbourhood: several ring crossings
  min_neighbours: 5
  flat_ratio: 0.05        # a principal axis spread below this share of the largest is flat
  noise_sigma_m: 0.03     # VLP-16 range accuracy
  max_points: 400         # scan points evaluated
  degenerate_ratio: 0.01  # translation information lambda_min/lambda_max below: degraded
  degenerate_sigma_m: 0.1 # ... and its weakest direction sigma above: degraded
  lost_after_s: 1.0       # no fit for longer: lost
