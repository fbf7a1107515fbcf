# A tiny closed loop for the end-to-end test: every method, two runs (one with missing wires).
# golden/tiny_report.json holds its scores as computed by the map-content commit (branch
# map-content, "map builder: fragments rejected by physics, bundles split, tower boxes, content
# paper|full"): the builder now clusters a bundle per phase and splits it into sub-conductors,
# and keeps only wires that hang from a tower with a plausible sag, so this short (300-frame)
# mapping pass maps fewer, but only true, wires and every method's scores changed. Before it:
# commit 009868b (each step a subcommand talking through files); the in-memory loop gave the
# same numbers.
name: tiny
sensor: configs/sensors/vlp16_single.yaml
mapping_frames: 300
frames: 40
snapshot_frame: 20
methods: [csm, imu_csm, ndt, gicp, secant]
runs:
  - {name: fast, speed_kmh: 30}
  - {name: slow, speed_kmh: 15, frames: 20, missing_fraction: 0.2}
