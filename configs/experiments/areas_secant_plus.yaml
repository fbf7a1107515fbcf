# The `paper` points of areas.yaml for secant_plus alone, five seeds: its along-span error
# against the bound. 10 grid points.
name: areas_secant_plus
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [secant_plus]
frames: -1
snapshot_frame: -1
grid:
  map_content: [paper]
  speed_kmh: [20, 50]
  seed: [1, 2, 3, 4, 5]
