# PCL NDT scan-to-map against the prior map cloud (towers + sampled wire curves), with IMU
# prediction as hdl_localization does. Every key is optional; these are the defaults.
ndt:
  resolution_m: 2.0
  step_size_m: 0.1
  epsilon: 0.0001
  max_iterations: 30
motion:
  use_imu: true           # false: constant-velocity prediction
  deskew: true
scan:
  min_range_m: 1.0
  max_range_m: 60.0
  voxel_m: 0.5
  min_points: 20
map_voxel_m: 0.5
wire_spacing_m: 0.5
inlier_distance_m: 1.0
degraded_inlier_ratio: 0.3
