# The paper's combined method (Sec. V): IMU-aided CSM every frame; at key frames (every
# keyframe_distance_m travelled since the last key frame tried, none near towers) the
# secant-slope match of the scan's wires against the map's reconstructed wires (Sec. IV)
# corrects position and yaw. Every key is optional; these are the defaults. The imu_csm keys
# (csm:, motion:, scan:, reference_scans, degraded_score) default to imu_csm's
# (configs/localizer/imu_csm.yaml), but for motion.tilt_compensates_acceleration, and may be
# overridden here too.
keyframe_distance_m: 10.0     # counted from the last key frame tried, accepted or not
tower_clearance_m: 40.0       # no key frame this close (horizontally) to a tower:
tower_steel_radius_m: 8.0     # a wire end with >= tower_steel_min_points map points within
tower_steel_depth_m: 8.0      # this radius, this depth to twice it below the end (its body)
tower_steel_min_points: 20
motion:
  tilt_compensates_acceleration: true  # tilt reference f - a, a from the velocity's change
  bias:                   # the IMU's biases (localizer/include/spanbench/localizer/imu_bias.hpp)
    static_init: true     # static alignment over the start hold (LocalizerInit::still_s)
    min_still_s: 1.0      # shorter holds are not used (FAST-LIO2: 10 scans)
    still_spread_ratio: 3.0       # refused when a sample spread exceeds this x the noise model's
    online: true          # gyro-bias Kalman filter on the fits' rotation against the gyro
    gyro_noise_density: 1.6968e-4 # ADIS16448 (configs/imus/adis16448.yaml)
    gyro_random_walk: 1.9393e-5   # the bias drift: steady-state time constant ~200 s
    accel_noise_density: 2.0e-3
    turn_on_sigma_dps: 0.2        # prior without an alignment
    rotation_noise_deg: 0.1    # a key frame yaw (every CSM frame is not used)
    gate_sigma: 3.0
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
  max_along_m: 3.0             # per-axis gates (wires' frame): a larger part is not applied,
  max_lateral_m: 3.0           # the other axes are
  max_vertical_m: 3.0
  max_yaw_deg: 2.0             # a larger yaw: no correction
  conductor_link_m: 0.12       # one conductor of a bundle per map wire (sub-conductors >= 0.3 m)
secant_scan:                   # the key-frame scan: full resolution, the sensor's whole range
  min_range_m: 1.0
  max_range_m: 100.0
  voxel_m: 0.0
  max_points: 60000
  min_points: 1
integrity:                # status from fitness and degeneracy (localizer/src/degeneracy.hpp)
  structure_radius_m: 6.0 # the previous scan's neighbourhood: several ring crossings
  min_neighbours: 5
  flat_ratio: 0.05        # a principal axis spread below this share of the largest is flat
  noise_sigma_m: 0.03     # VLP-16 range accuracy
  max_points: 400         # scan points evaluated
  degenerate_ratio: 0.01  # translation information lambda_min/lambda_max below: degraded
  degenerate_sigma_m: 0.1 # ... and its weakest direction sigma above: degraded
  lost_after_s: 1.0       # no fit for longer: lost
