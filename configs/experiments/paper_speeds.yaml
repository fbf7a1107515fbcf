# The paper's Sec. V-D / Figs. 14-15: 10 to 50 km/h in 5 km/h steps over the same distance, not
# the same time: every speed flies the whole tower 0-2 pass (areas A-E, `frames: -1`), every
# method on the `paper` map, five seeds per speed (mean and 95 % interval in report.md).
# The rates are the KITTI devkit's drift (sim/src/scoring.cpp): from every 10th frame, segments
# of 10, 20, 50, 100, 200 and 400 m of travelled ground-truth path; trans_err_pct = the mean of
# |translation error of the segment's relative pose| / its length x 100 %, rot_err_deg_per_100m
# = the mean of its rotation angle / length in deg per 100 m. The paper does not define its
# "translation error percentage (%)" or "rotation error percentage (%)"; its Figs. 14-15 are
# plots whose values the text does not give, only the levels quoted below.
# 45 grid points: long; spread it with --shard K/N and spanbench merge (docs/experiments.md).
name: paper_speeds
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_content: paper
frames: -1
snapshot_frame: -1
grid:
  speed_kmh: [10, 15, 20, 25, 30, 35, 40, 45, 50]
  seed: [1, 2, 3, 4, 5]
paper:
  source: >-
    Paper: Shao, Li et al., "UAV positioning algorithm based on the secant slope characteristics
    of transmission lines", Sec. V-D, Figs.
    14-15. Its methods: CSM method [23] = our `csm`, IMU-aided CSM method [30] = `imu_csm`, "our
    method" = `secant`.
  rows:
    - ref: Fig. 14(a)-(c)
      absent: true
      quote: >-
        Including 10km / h, 15km / h, 20km / h, ...50km/h calculate their translation error
        percentage (%), and rotation error percentage $(\%)$. The results are shown in Figure 14(a),
        (b), (c) and figure 15(a), (b), (c).
      note: >-
        plots only: the values per speed are not in the text. The rows below are the levels the
        text says the rates reach ("increase with the increase of flight speed [...] and finally
        tends to a certain range"), compared at every speed.
    - {ref: Fig. 14, method: csm, metric: trans_err_pct, approx: 40, quote: "The translation error rate of CSM algorithm is about 40%, that of IMU-aided CSM method is about 10%, and that of our method is about 2%."}
    - {ref: Fig. 14, method: imu_csm, metric: trans_err_pct, approx: 10, quote: "The translation error rate of CSM algorithm is about 40%, that of IMU-aided CSM method is about 10%, and that of our method is about 2%."}
    - {ref: Fig. 14, method: secant, metric: trans_err_pct, approx: 2, quote: "The translation error rate of CSM algorithm is about 40%, that of IMU-aided CSM method is about 10%, and that of our method is about 2%."}
    - {ref: Fig. 15, method: csm, metric: rot_err_deg_per_100m, approx: 10, quote: "The rotation error rate of CSM algorithm is about 10%, that of IMU-aided CSM method is about 2%, and that of our method is within 1%.", note: "the paper's rotation 'percentage (%)' is undefined; ours is deg/100 m (KITTI r_err x 100)."}
    - {ref: Fig. 15, method: imu_csm, metric: rot_err_deg_per_100m, approx: 2, quote: "The rotation error rate of CSM algorithm is about 10%, that of IMU-aided CSM method is about 2%, and that of our method is within 1%.", note: "the paper's rotation 'percentage (%)' is undefined; ours is deg/100 m (KITTI r_err x 100)."}
    - {ref: Fig. 15, method: secant, metric: rot_err_deg_per_100m, at_most: 1, quote: "The rotation error rate of CSM algorithm is about 10%, that of IMU-aided CSM method is about 2%, and that of our method is within 1%.", note: "the paper's rotation 'percentage (%)' is undefined; ours is deg/100 m (KITTI r_err x 100)."}
