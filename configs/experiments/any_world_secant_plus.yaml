# secant_plus alone on sampled worlds: the first 12 worlds of any_world.yaml (sampler seed 1)
# x 3 inspection patterns drawn by the flight sampler (beside, over the axis, hovering at the
# towers) x both map contents, realistic conditions, the survey-grade prior map, no start hold.
# Two-span flights (towers 0-2). Its report's distribution table is what the README cites for
# secant_plus on worlds nobody tuned it on. About 70 minutes on 2 cores with --shards 2.
name: any_world_secant_plus
conditions: configs/conditions/default.yaml
world_sample_seed: 1
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [secant_plus]
map_noise: survey
frames: -1
snapshot_frame: -1
grid:
  world_sample: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
  map_content: [paper, full]
  flight_pattern: [beside, over_axis, hover]
  start_hold_s: [0]
