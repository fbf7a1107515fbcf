# Verdicts on worlds nobody tuned for: 24 worlds drawn by the world sampler (every voltage class
# and layout, bundles 1-4, 0-2 shield wires, spans 150-900 m at the conductor's everyday
# tension, turns, flat to steep terrain, no trees to forest; worlds/sampler.hpp) x 3 inspection
# patterns drawn by the flight sampler (sides, offsets and 10-60 km/h; sim/flight_sampler.hpp)
# x both map contents, under realistic conditions, the prior map from a survey-grade mapping
# trajectory, no start hold (the filters estimate the IMU's turn-on biases in flight).
# Two-span flights (towers 0-2). Spread it: spanbench run ... --shard 1/2 and --shard 2/2 side
# by side, then spanbench merge (docs/experiments.md); `spanbench world --sample 24 --seed 1` writes the
# same recipes out for a look or a re-run of one cell.
name: any_world
conditions: configs/conditions/default.yaml
world_sample_seed: 1
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_noise: survey
frames: -1
snapshot_frame: -1
grid:
  world_sample: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                 22, 23]
  map_content: [paper, full]
  flight_pattern: [beside, over_axis, hover]
  start_hold_s: [0]
