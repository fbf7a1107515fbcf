# A tiny closed loop for the end-to-end test: every method, two runs (one with missing wires).
# golden/tiny_report.json holds its scores as computed before the closed loop became a library
# (commit 009868b, each step a subcommand talking through files); the in-memory loop must give
# the same numbers.
name: tiny
sensor: configs/sensors/vlp16_single.yaml
mapping_frames: 300
frames: 40
snapshot_frame: 20
methods: [csm, imu_csm, ndt, gicp, secant]
runs:
  - {name: fast, speed_kmh: 30}
  - {name: slow, speed_kmh: 15, frames: 20, missing_fraction: 0.2}
