# What each part of secant_plus buys: the full filter beside itself without wires (tower planes
# and the map cloud only), without towers (wires only), with rigid map wires (no sag or swing
# since mapping) and with the wire shapes estimated instead of considered; lio (the same filter
# core on map planes, no wire model) for reference. The demo's world and pass (36 km/h, towers
# 0-2, realistic conditions, hold found from the IMU), both map contents, three seeds each
# (flight noise and conditions draws): the summary gives every figure's mean and 95 % interval
# and each filter's ANEES test over the seeds.
name: ablations
world: worlds/presets/default.yaml
sensor: configs/sensors/vlp16.yaml
imu: configs/imus/adis16448.yaml
conditions: configs/conditions/default.yaml
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
localizer_configs: configs/localizer
methods:
  - secant_plus
  - {name: secant_plus_no_wires, method: secant_plus, set: {measurement: {max_wire_points: 0}}}
  - {name: secant_plus_no_towers, method: secant_plus, set: {measurement: {max_tower_points: 0}}}
  - name: secant_plus_rigid
    method: secant_plus
    set: {measurement: {sag_temperature_sigma_k: 0.0, swing_sigma_deg: 0.0}}
  - name: secant_plus_estimated_shapes
    method: secant_plus
    set: {measurement: {consider_shapes: false}}
  - lio
map_noise_m: 0.02
map_noise_deg: 0.05
frames: -1
snapshot_frame: -1
grid:
  map_content: [paper, full]
  seed: [1, 2, 3]
