# A tiny closed loop for the end-to-end test: every method, two runs (one with missing wires).
# golden/tiny_report.json holds its scores, and RunCli compares every number of a fresh run
# with it but the timings. A change that moves a number regenerates the file
# (spanbench run tests/experiment/golden/tiny.yaml --out DIR; copy DIR/report.json) and says in
# its commit body which numbers moved and why.
#
name: tiny
# The ideal pipeline's regression: ideal conditions and per-frame map noise, named explicitly.
conditions: configs/conditions/ideal.yaml
map_noise: iid
sensor: configs/sensors/vlp16_single.yaml
mapping_frames: 300
frames: 40
snapshot_frame: 19       # within both runs: the slow one flies 20 frames
methods: [csm, imu_csm, ndt, gicp, secant]
runs:
  - {name: fast, speed_kmh: 30}
  - {name: slow, speed_kmh: 15, frames: 20, missing_fraction: 0.2}
