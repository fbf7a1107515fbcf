# lio: a FAST-LIO2-style tightly coupled LiDAR-inertial odometry on the prior map (Xu et al.
# 2022). The state is secant_plus's: the IMU's position, velocity, attitude, accelerometer and
# gyro biases in the map frame (15 error states), propagated with every IMU sample to each
# sweep's end; the sweep is deskewed by back-propagation and updated by an iterated EKF with
# point-to-plane residuals against planes fitted to the 5 nearest points of the prior map's
# cloud. No wire model (a `paper` map's sampled wire curves are plain points) and no map
# building: the map is the prior. Every key is optional; these are the defaults.
imu:                                  # Kalibr continuous-time units (configs/imus/adis16448.yaml)
  gyroscope_noise_density: 1.6968e-4    # rad/s/sqrt(Hz)
  gyroscope_random_walk: 1.9393e-5      # rad/s^2/sqrt(Hz)
  accelerometer_noise_density: 2.0e-3   # m/s^2/sqrt(Hz)
  accelerometer_random_walk: 3.0e-3     # m/s^3/sqrt(Hz)
  gravity_mps2: 9.80665                 # along -z (ENU), the IMU model's value
  accel_bias_sigma_mps2: 0.157          # bias priors (start at 0): the data sheet's turn-on
  gyro_bias_sigma_radps: 3.49e-3        # biases (ADIS16448 Rev. H: 16 mg, 0.2 deg/s, 1 sigma),
                                        # as secant_plus; both estimated online
  position_sigma_m: 0.02                # the start pose is known, not exact
  velocity_sigma_mps: 0.05
  attitude_sigma_deg: 0.05
measurement:
  map_voxel_m: 0.5              # the map cloud downsampled once (FAST-LIO2's filter_size_map)
  wire_spacing_m: 0.5           # `paper`: wire curves sampled this often into the cloud (as gicp)
  plane_neighbours: 5           # k nearest map points per plane (FAST-LIO2's NUM_MATCH_POINTS)
  max_neighbour_distance_m: 2.2 # k-th neighbour farther: no plane (FAST-LIO2: 5 m^2 squared)
  plane_tolerance_m: 0.1        # a neighbour farther off the fitted plane: no plane (FAST-LIO2)
  range_noise_sigma_m: 0.03     # VLP-16 range accuracy (1 sigma)
  beam_divergence_mrad: 3.0     # beam footprint: sigma += range * divergence / 2 (in quadrature)
  map_sigma_m: 0.03             # per-point map error: the survey-grade mapping trajectory
  gate_chi2: 10.8               # gate on the residual's predicted variance (1 dof, 99.9 %)
  huber_k: 1.345                # Huber threshold on the whitened residual (95 % efficiency)
hold:                           # the start hold, found in the IMU data (as imu_csm, gicp, ...)
  detect: true
  min_still_s: 1.0              # shorter holds are not used
  still_spread_ratio: 3.0       # a window whose sample spread exceeds this x the model's moved
  zupt_sigma_mps: 0.01          # zero-velocity sigma: what the 5-sigma detector can miss
scan:                           # deskewed points: the sensor's whole range, FAST-LIO2's voxel
  min_range_m: 1.0
  max_range_m: 100.0
  voxel_m: 0.5
  max_points: 2000              # the point budget (evenly thinned beyond it)
  min_points: 1
max_iterations: 4               # IEKF linearisations per scan (FAST-LIO2: 4)
convergence_m: 0.001            # a step below both has converged (FAST-LIO2: 0.001)
convergence_deg: 0.05
degenerate_eigenvalue: 100.0    # pose information eigenvalue below: degraded (sigma 0.1 m)
lost_after_s: 2.0               # no plane matched this long: lost
map_error:                # the prior map's own survey error (common to every match), added to
  horizontal_sigma_m: 0.03 # the reported position covariance: the survey model's defaults
  vertical_sigma_m: 0.05
