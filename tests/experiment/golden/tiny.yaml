# A tiny closed loop for the end-to-end test: every method, two runs (one with missing wires).
# golden/tiny_report.json holds its scores. History: commit 009868b (each step a subcommand
# talking through files) gave the numbers the in-memory loop reproduced exactly (63c1c2d);
# regenerated after the secant fixes (9661e8d: secant's are_deg only) and the map builder's
# physics checks and bundle split (map-content: this short 300-frame mapping pass now maps
# fewer, but only true, wires, so every method's scores moved); regenerated for the grid keys
# (`maps`, and per run `point`, `grid`, `world_dir`, `map_dir`; no score moved); csm, imu_csm,
# ndt and gicp now grade their frames by fitness and degeneracy (localizer/src/degeneracy.hpp):
# their degraded/lost counts and confidently_wrong_frames moved, no estimate did; the map's pose
# noise turns each scan about its sensor (it turned the cloud about the world origin) and the
# ground is the lowest surface point (never a wire or a stray return): the map moved, so ndt's
# and gicp's scores did (ATE 0.061/0.072 -> 0.049/0.064 m, 0.257/0.401 -> 0.139/0.091 m); the
# `full` cloud keeps the raw wire points (what a point-cloud user registers to): ndt's and
# gicp's scores moved (ATE 0.049/0.064 -> 0.041/0.047 m, 0.139/0.091 -> 0.142/0.101 m), and
# `degraded` now also needs the weakest direction's sigma above degenerate_sigma_m (0.1 m),
# which kept their degraded counts at 0; the IMU-aided predictions estimate the gyro bias online
# from their fits (localizer/README.md, "IMU biases"; no hold here, so no static alignment):
# the ideal IMU has none, so only the estimate's noise moves imu_csm's ARE (6th digit), ndt's
# (ATE 0.0407/0.0474 -> 0.0406/0.0478 m) and gicp's (0.142/0.101 -> 0.172/0.089 m); csm and
# secant did not move; ndt stops after 10 iterations (was 30) and ndt/gicp register to the
# non-wire cloud plus each wire once (the map's wires.pcd split): ndt ATE 0.0406/0.0478 ->
# 0.0392/0.0449 m, gicp 0.172/0.089 -> 0.133/0.103 m; tower columns 2 m wide, filled by their
# occupied (not spanned) height, touching boxes merged, and the paper cloud's ground test also
# local (the lattice-tower map fix, localizer/README.md): this map's separation precision
# 0.974 -> 0.935, a wire of 72 B; ndt ATE 0.0392/0.0449 -> 0.0392/0.0452 m, gicp 0.133/0.103 ->
# 0.129/0.130 m; csm, imu_csm and secant did not move. Tower columns are counted without their
# wire-like points (stacked conductors fill no column): the map's tower boxes moved, its wires
# did not; ndt ATE 0.0392/0.0452 -> 0.0392/0.0452 m (5th digit), gicp 0.129/0.130 ->
# 0.127/0.095 m; csm, imu_csm and secant did not move. The start hold is found in the IMU data
# (no longer read from the ground truth): a start at rest is predicted with the running means
# of its first samples until the take-off is seen, here within the first second (no hold is
# long enough to align): imu_csm and secant ATE 0.0074/0.0013 -> 0.011/0.004 m, ndt and gicp
# moved with them; csm did not. Insulator strings are trimmed off the wires' ends (wire_trim):
# separation precision 0.935 -> 0.999, a wire of 64 B; ndt ATE 0.0402/0.0455 -> 0.0405/0.0453
# m, gicp 0.141/0.132 -> 0.146/0.128 m; csm, imu_csm and secant did not move. Status counts
# are the protection-level rule's over the scored frames (no method here states a covariance:
# every frame degraded). ndt and gicp report the covariance of their scan's information against
# the map (plus the map's survey error), csm and imu_csm its sum over their frames: their NEES
# and integrity counts appeared, ndt's and gicp's frames became ok; no estimate moved. Each
# method's error is also split along / across / vertical per zone (decomposition_m). The bound's
# returns carry the simulator's noise (loop/bound_noise.hpp) and its ratios are also lateral and
# vertical (bound_ratio_lateral, bound_ratio_vertical): null here, like bound_ratio, as neither
# run reaches a span frame (the bound's span_frames stay 0); no number moved. A change that
# moves a number must say so here.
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
