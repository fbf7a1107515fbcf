# The paper's combined method (Sec. V): IMU-aided CSM every frame; at key frames (every
# keyframe_distance_m travelled) the secant-slope match of the scan's wires against the map's
# reconstructed wires (Sec. IV) corrects position and yaw. Every key is optional; these are the
# defaults. The imu_csm keys (csm:, motion:, scan:, reference_scans, degraded_score) default to
# imu_csm's (configs/localizer/imu_csm.yaml) and may be overridden here too.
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
secant_scan:                   # the key-frame scan: full resolution, the sensor's whole range
  min_range_m: 1.0
  max_range_m: 100.0
  voxel_m: 0.0
  max_points: 60000
  min_points: 1
