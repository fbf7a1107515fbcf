# The default closed-loop experiment (spanbench demo): the default world's first three towers at
# 36 km/h cruise — the paper's areas A (tower), B (span), C (tower), D (span), E (tower), with
# 10 s minimum-jerk ramps scored apart from cruise — every method on the `paper` map (towers +
# fitted wires, what the paper stores), built from a mapping pass over the same stretch.
# Both flights under realistic conditions (configs/conditions/default.yaml: a multirotor on
# straight legs in a 5 m/s breeze with Dryden gusts, the IMU's turn-on biases and the other
# device errors, an unsynchronised clock, conductors mapped at 10 °C and flown at 30 °C,
# return-strength noise and porous crowns).
name: default
world: worlds/presets/default.yaml
sensor: configs/sensors/vlp16.yaml
imu: configs/imus/adis16448.yaml
conditions: configs/conditions/default.yaml
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
localizer_configs: configs/localizer
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_content: paper
map_noise_m: 0.02
map_noise_deg: 0.05
frames: -1               # the whole pass (91 s of flight)
snapshot_frame: 300
runs:
  - {name: 36kmh}
