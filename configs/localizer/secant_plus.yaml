# secant_plus: a tightly coupled wire-aided error-state Kalman filter (Sola 2017). The state is
# the IMU's position, velocity, attitude, accelerometer and gyro biases in the map frame (15
# error states), propagated with every IMU sample; each scan is deskewed with that propagation
# and updated by an iterated EKF (FAST-LIO2) with point-to-curve residuals against every mapped
# wire and point-to-plane residuals against the tower cloud. Every key is optional; these are
# the defaults.
imu:                                  # Kalibr continuous-time units (configs/imus/adis16448.yaml)
  gyroscope_noise_density: 1.6968e-4    # rad/s/sqrt(Hz)
  gyroscope_random_walk: 1.9393e-5      # rad/s^2/sqrt(Hz)
  accelerometer_noise_density: 2.0e-3   # m/s^2/sqrt(Hz)
  accelerometer_random_walk: 3.0e-3     # m/s^3/sqrt(Hz)
  gravity_mps2: 9.80665                 # along -z (ENU), the IMU model's value
  accel_bias_sigma_mps2: 0.157          # prior sigma of the accelerometer bias (starts at 0):
  gyro_bias_sigma_radps: 3.49e-3        # ... and the gyro's; the turn-on biases of the data
                                        # sheet (ADIS16448 Rev. H: 16 mg, 0.2 deg/s, 1 sigma)
  position_sigma_m: 0.02                # the start pose is known, not exact
  velocity_sigma_mps: 0.05
  attitude_sigma_deg: 0.05
measurement:
  range_noise_sigma_m: 0.03     # VLP-16 range accuracy (1 sigma)
  beam_divergence_mrad: 3.0     # beam footprint: sigma += range * divergence / 2 (in quadrature)
  wire_end_margin_m: 10.0       # points this close to a curve end are tower steel (as secant)
  wire_gate_chi2: 13.8          # Mahalanobis gate of a wire residual (2 dof, 99.9 %)
  plane_gate_chi2: 10.8         # ... of a tower point-to-plane residual (1 dof, 99.9 %)
  plane_radius_m: 1.0           # map neighbours of a tower point for its plane (PCA)
  cloud_height_only: true       # the cloud outside the tower boxes (ground, trees) gives the
                                # height only, whatever its local tilt (gentle or porous)
  level_plane_deg: 10.0         # a map plane flatter than this constrains the height only (its
                                # horizontal information is slope x vertical: a vertical error
                                # over a 2 deg slope is 29x that error horizontally)
  ring_spacing_deg: 2.0         # the lasers' vertical spacing: a tower search's best must span
                                # more than one ring (half a spacing at its range)
  plane_min_neighbours: 6       # fewer: no plane
  plane_max_eigen_ratio: 0.1    # lambda_min / lambda_mid above this: not planar, skipped
  max_wire_points: 2000         # point budgets per scan (real time)
  max_tower_points: 1000
  huber_k: 1.345                # Huber threshold on the whitened residual (95 % efficiency)
  map_sigma_m: 0.15             # common map error of each wire (3-D offset shared by its
                                # points; the maps' wire curves are 0.09-0.17 m mean off)
  cloud_sigma_m: 0.03           # the same for each tower box's cloud and the rest of the cloud
  map_error_persists: true      # offsets persist between scans: Schmidt consider parameters
                                # whose cross-covariance the filter carries; false: fresh per scan
  map_error_length_m: 50.0      # their correlation length along the path flown (Gauss-Markov)
  sag_temperature_sigma_k: 15.0 # each wire's shape since mapping, two states (swing, sag
                                # change at mid-span); prior: a conductor this much warmer
  expansion_per_k: 19.3e-6      # (ACSR), dS = 1.5 a alpha dT, and a blow-out of
  swing_sigma_deg: 5.0          # this much about the chord. 0 and 0: none (rigid map wires)
  shape_walk_m_per_sqrt_s: 0.01 # their random walk (temperature drift, slow sway)
  shape_correlation: 0.9        # prior correlation between wires (shared weather, current)
  consider_shapes: true         # Schmidt consider parameters (not estimated); false: estimated
scan:                           # deskewed points: the sensor's whole range, a fine voxel
  min_range_m: 1.0
  max_range_m: 100.0
  voxel_m: 0.1
  max_points: 60000
  min_points: 1
max_iterations: 5               # IEKF re-linearisations per scan
convergence_m: 1.0e-3           # stop when the step is below both
convergence_deg: 0.01
degenerate_eigenvalue: 100.0    # smallest information eigenvalue below this: degraded
lost_after_s: 2.0               # nothing matched for longer: lost
map_error:                # the prior map's own survey error (common to every match), added to
  horizontal_sigma_m: 0.03 # the reported position covariance: the survey model's defaults
  vertical_sigma_m: 0.05
