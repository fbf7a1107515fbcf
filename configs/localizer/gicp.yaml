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
