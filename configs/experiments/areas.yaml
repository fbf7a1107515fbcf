# The paper's areas, both maps: towers 0-2 (areas A-E, two spans) at 20 and 50 km/h cruise, every
# method on both map variants (`paper`: towers + fitted wires; `full`: every mapping point,
# ground, trees and raw wire points included), three seeds per point (mean and 95 % interval in report.md). 12 grid points; spread
# it with --shard K/N and spanbench merge (docs/experiments.md).
name: areas
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
frames: -1
snapshot_frame: -1
grid:
  map_content: [paper, full]
  speed_kmh: [20, 50]
  seed: [1, 2, 3]
