# The paper's Sec. V-B / Table 1: 30 frames of each method against the truth. The paper picks 30
# frames "during the positioning process" and compares each method's 30-frame sub-map of the
# transmission line with the real one; a sub-map is the 30 scans placed at the method's poses, so
# its error is those frames' pose error (a point at range r moves by at most |Δp| + r·|Δθ|).
# Ours: the A-D flight at the paper's 10 km/h, every method run from the true start pose, scored
# on frames 785-814 only (`score_first_frame`): 30 frames in the middle of span S0 (area B, the
# transmission-line stretch), about 200 m after the standstill start. `time_s` is the sum of
# those 30 frame times (the paper's t: "time of calculation and sub-map building"). Five seeds
# (each its own IMU noise, scans and prior map).
name: paper_submap
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_content: paper
frames: 815              # the run: start (a 5 s hold, 50 frames) to the window
score_first_frame: 785   # the 30 scored frames: 785-814
snapshot_frame: -1
grid:
  speed_kmh: [10]
  seed: [1, 2, 3, 4, 5]
paper:
  source: >-
    Paper: Shao, Li et al., "UAV positioning algorithm based on the secant slope characteristics
    of transmission lines", Sec. V-B, Table 1.
    Its methods: CSM method [23] = our `csm`, IMU-aided CSM method [30] = `imu_csm`, "our
    method" = `secant`.
  rows:
    - ref: Table 1
      absent: true
      quote: >-
        we use the method in [31] to calculate the average translation error (ATE), average
        rotation error (ARE), and time of calculation and sub-map building (t) of the three
        algorithms for pose estimation, as shown in Table 1.
      note: Table 1's cells are not in the text; only the ratios and our method's t below are.
    - {ref: Table 1, method: csm, metric: ate_m, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: csm, metric: are_deg, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: csm, metric: time_s, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: imu_csm, metric: ate_m, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: imu_csm, metric: are_deg, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: imu_csm, metric: time_s, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: secant, metric: ate_m, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - {ref: Table 1, method: secant, metric: are_deg, absent: true, quote: "TABLE 1. Algorithm performance evaluation."}
    - ref: Table 1
      method: secant
      metric: ate_m
      ratio_pct: 26.9
      of: csm
      quote: &ratios >-
        ATE is 26.9% of CSM method,17.07% of IMU-aided CSM method; ARE is 3.64% of CSM method,
        10.38% of IMU-aided CSM method.
    - {ref: Table 1, method: secant, metric: ate_m, ratio_pct: 17.07, of: imu_csm, quote: *ratios}
    - {ref: Table 1, method: secant, metric: are_deg, ratio_pct: 3.64, of: csm, quote: *ratios}
    - {ref: Table 1, method: secant, metric: are_deg, ratio_pct: 10.38, of: imu_csm, quote: *ratios}
    - ref: Table 1
      method: secant
      metric: time_s
      value: 0.032
      quote: >-
        our method only takes 0.032 seconds to process 30 frames of data and build graphs
      note: >-
        the paper's PC (i5, 3.4 GHz) against ours (2 shared cores); ours sums the frame times.
