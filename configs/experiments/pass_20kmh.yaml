# The earlier demo: the default world, a mapping flight over its first span for the prior map
# (`full` content), then one 40 s inspection pass at 20 km/h from tower zone T0 into span S0.
name: pass_20kmh
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
world: worlds/presets/default.yaml
sensor: configs/sensors/vlp16.yaml
imu: configs/imus/adis16448.yaml
mapping_flight: configs/flights/mapping.yaml
flight: configs/flights/inspect.yaml
localizer_configs: configs/localizer
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
mapping_frames: 1500     # 150 s at 10 km/h: the first span and a half
frames: 400              # 40 s of the inspection pass
map_noise_m: 0.02
map_noise_deg: 0.05
snapshot_frame: 200
runs:
  - {name: 20kmh, speed_kmh: 20}
