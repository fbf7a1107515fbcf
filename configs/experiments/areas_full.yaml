# The demo (configs/experiments/default.yaml: towers 0-2 at 36 km/h, areas A-E) on the `full`
# map (every mapping point: ground, trees and raw wire points) instead of the paper's.
name: areas_full
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_content: full
snapshot_frame: 300
runs:
  - {name: 36kmh}
