# Velodyne VLP-16 (docs/physical-defaults.md): lasers in firing order, timing from the manual,
# vertical offsets from ros-drivers/velodyne VLP16db.yaml.
name: vlp16
elevation_deg: [-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15]
vertical_offset_mm: [11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1, 5.1, -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2]
laser_period_us: 2.304
sequence_period_us: 55.296
rotation_hz: 10            # 5–20 Hz; azimuth step 0.199° at 10 Hz
min_range_m: 0.9
max_range_m: 100
range_noise_sigma_m: 0.03
range_quantum_m: 0.002
beam_mode: divergence      # single | divergence
divergence_h_mrad: 3.0     # VLS-128 figure; no VLP-16 value confirmed
divergence_v_mrad: 1.5
subrays: 8
return_mode: strongest     # strongest | last | dual
return_separation_m: 1.0   # echoes closer than this merge (mixed pixels)
min_return_energy: 0.1     # a 10 % full-footprint target at the reference range is just seen
energy_reference_range_m: 100
T_body_lidar:              # upright, 10 cm below the body origin
  translation_m: [0, 0, -0.1]
  rpy_deg: [0, 0, 0]
