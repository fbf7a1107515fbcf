# A quick look at the closed loop on sampled worlds: three worlds of any_world.yaml (sampler
# seed 1: two 110 kV delta lines of single conductors, a 220 kV donau line), a sampled `beside`
# inspection pass over towers 0-2 without a start hold, realistic conditions, the survey-grade
# `paper` map; secant_plus and imu_csm (the IMU-aided baseline). About 8 minutes on 2 cores.
name: any_world_quick
conditions: configs/conditions/default.yaml
world_sample_seed: 1
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [secant_plus, lio, imu_csm]
map_noise: survey
frames: -1
snapshot_frame: -1
grid:
  world_sample: [1, 6, 18]
  map_content: [paper]
  flight_pattern: [beside]
  start_hold_s: [0]
