# The paper's Sec. V-D sweep: the same inspection pass at 10 to 50 km/h, every method, 30 s each.
name: speed_sweep
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus]
mapping_frames: 1500
frames: 300
snapshot_frame: -1
runs:
  - {name: kmh10, speed_kmh: 10}
  - {name: kmh20, speed_kmh: 20}
  - {name: kmh30, speed_kmh: 30}
  - {name: kmh40, speed_kmh: 40}
  - {name: kmh50, speed_kmh: 50}
