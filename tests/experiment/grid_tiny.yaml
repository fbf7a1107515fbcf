# A tiny grid for tests/experiment/grid_cli_test.cpp: 2 speeds × 2 seeds on the single-ray
# sensor, one world, a prior map per seed (100 mapping frames), 12 inspection frames a point.
name: grid_tiny
# Ideal, named: the test checks that a seed changes the noise but never the flown path, which
# under realistic conditions follows the seed's gusts.
conditions: configs/conditions/ideal.yaml
sensor: configs/sensors/vlp16_single.yaml
mapping_frames: 100
frames: 12
snapshot_frame: -1
methods: [imu_csm, ndt]
grid:
  speed_kmh: [15, 30]
  seed: [1, 2]
