# The map builder on worlds nobody tuned it on: the 24 worlds of any_world.yaml (world sampler,
# seed 1), each mapped from a realistic mapping flight (beside and below the outer phase at
# 20 km/h over towers 0-2, moved clear of ground and trees) with the survey-grade trajectory,
# under realistic conditions; a 2-frame inspection pass per world only so that each map is
# built and scored. tools/map-table turns the run's map_stats.json files into
# docs/results/any_world_maps.md.
name: any_world_maps
conditions: configs/conditions/default.yaml
world_sample_seed: 1
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [secant]
map_noise: survey
frames: 2
snapshot_frame: -1
grid:
  world_sample: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                 22, 23]
  map_content: [paper]
  flight_pattern: [beside]
