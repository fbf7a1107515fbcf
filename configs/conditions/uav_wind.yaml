# The flight model alone: the multirotor of default.yaml's `uav:` (its defaults: PX4 gains,
# rotor drag, Dryden gusts, straight legs between the tower offsets) in default.yaml's winds,
# with the conductors at their reference temperature and an ideal IMU and clock. The winds
# also blow the conductors out, as they must (one air for both): the flight model's share of
# the realistic conditions' effect on the closed loop.
name: uav_wind
uav:
  model: multirotor
  height_policy: straight
  yaw_policy: along_line
mapping:
  conductor_temperature_c: 10
  wind_speed_mps: 1
  wind_from_deg: 200
inspection:
  conductor_temperature_c: 10
  wind_speed_mps: 5
  wind_from_deg: 200
