# The paper's Sec. V-D sweep over the same distance, not the same time: the whole tower 0-2
# pass (areas A-E; minimum-jerk ramps at 1 m/s², scored apart from cruise) at 10 to 50 km/h,
# every method, five seeds per speed (each seed its own IMU noise, scans, dropouts and prior
# map; the terrain is the world's). 25 grid points; report.json/report.md carry the mean and
# 95 % interval per speed.
# Long: spread it over cores or machines with --shard K/N and spanbench merge (docs/experiments.md).
name: speed_sweep
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
frames: -1               # the whole pass at every speed: the distance is fixed
snapshot_frame: -1
grid:
  speed_kmh: [10, 20, 30, 40, 50]
  seed: [1, 2, 3, 4, 5]
