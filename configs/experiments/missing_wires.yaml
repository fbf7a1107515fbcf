# Stress test: sections of every wire removed from what the sensor sees (0, 20, 40, 60 %).
name: missing_wires
methods: [imu_csm, ndt, gicp, secant, secant_plus]
mapping_frames: 1500
frames: 300
snapshot_frame: 150
runs:
  - {name: missing00, missing_fraction: 0.0}
  - {name: missing20, missing_fraction: 0.2}
  - {name: missing40, missing_fraction: 0.4}
  - {name: missing60, missing_fraction: 0.6}
