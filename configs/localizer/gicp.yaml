# PCL GICP scan-to-map against the prior map cloud (PriorMap::Cloud: the non-wire cloud + each
# wire once, raw points on `full`, sampled curves on `paper`), with IMU
# prediction as hdl_localization does. Every key is optional; these are the defaults.
gicp:
  max_correspondence_m: 2.0
  k_correspondences: 20
  epsilon: 0.0001
  max_iterations: 30
motion:
  use_imu: true           # false: constant-velocity prediction
  deskew: true
  bias:                   # the IMU's biases (localizer/include/spanbench/localizer/imu_bias.hpp)
    static_init: true     # static alignment over the start hold (LocalizerInit::still_s)
    min_still_s: 1.0      # shorter holds are not used (FAST-LIO2: 10 scans)
    still_spread_ratio: 3.0       # refused when a sample spread exceeds this x the noise model's
    online: true          # gyro-bias Kalman filter on the fits' rotation against the gyro
    gyro_noise_density: 1.6968e-4 # ADIS16448 (configs/imus/adis16448.yaml)
    gyro_random_walk: 1.9393e-5   # the bias drift: steady-state time constant ~200 s
    accel_noise_density: 2.0e-3
    turn_on_sigma_dps: 0.2        # prior without an alignment
    rotation_noise_deg: 0.06   # a map fit: 3 cm over 30 m
    gate_sigma: 3.0
scan:
  min_range_m: 1.0
  max_range_m: 60.0
  voxel_m: 0.5
  min_points: 20
map_voxel_m: 0.5
wire_spacing_m: 0.5
inlier_distance_m: 1.0
degraded_inlier_ratio: 0.3
integrity:                # status from fitness and degeneracy (localizer/src/degeneracy.hpp)
  structure_radius_m: 1.0 # target neighbourhood of a scan point
  min_neighbours: 5
  flat_ratio: 0.05        # a principal axis spread below this share of the largest is flat
  noise_sigma_m: 0.03     # VLP-16 range accuracy
  max_points: 400         # scan points evaluated
  degenerate_ratio: 0.01  # translation information lambda_min/lambda_max below: degraded
  degenerate_sigma_m: 0.1 # ... and its weakest direction sigma above: degraded
  lost_after_s: 1.0       # no fit for longer: lost
map_error:                # the prior map's own survey error (common to every match), added to
  horizontal_sigma_m: 0.03 # the reported position covariance: the survey model's defaults
  vertical_sigma_m: 0.05
