# The paper's Sec. V-C / Tables 2-4: the whole A-D flight at 10 km/h (towers 0-2: areas A tower,
# B span, C tower, D span, then E tower; minimum-jerk ramps at 1 m/s^2), every method on the
# `paper` map (towers + fitted wires, what the paper stores), three seeds. Ours per area are the
# report's areas in flight order (the zones of tower_zone_radius_m); the paper's E is not flown
# (its flight ends in D). Table 4's "time of calculation and mapping" is ours' sum of frame
# times (time_s) and mean per frame (frame_ms).
name: paper_flight
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [csm, imu_csm, ndt, gicp, secant, secant_plus, lio]
map_content: paper
frames: -1
snapshot_frame: 1200
grid:
  speed_kmh: [10]
  seed: [1, 2, 3]
paper:
  source: >-
    Paper: Shao, Li et al., "UAV positioning algorithm based on the secant slope characteristics
    of transmission lines", Sec. V-C, Tables
    2-4. Its methods: CSM method [23] = our `csm`, IMU-aided CSM method [30] = `imu_csm`, "our
    method" = `secant`.
  rows:
    - ref: Table 2
      absent: true
      quote: TABLE 2. Comparison of average translation errors of three algorithms in different areas.
      note: Table 2's cells are not in the text; only the sentences quoted below are.
    - {ref: Table 2, method: csm, metric: ate_m, area: A, approx: 2, quote: "in area A, the translation errors of the three algorithms are not very large, about two meters."}
    - {ref: Table 2, method: csm, metric: ate_m, area: B, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: csm, metric: ate_m, area: C, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: csm, metric: ate_m, area: D, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: imu_csm, metric: ate_m, area: A, approx: 2, quote: "in area A, the translation errors of the three algorithms are not very large, about two meters."}
    - {ref: Table 2, method: imu_csm, metric: ate_m, area: B, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: imu_csm, metric: ate_m, area: C, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: imu_csm, metric: ate_m, area: D, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: secant, metric: ate_m, area: A, approx: 2, quote: "in area A, the translation errors of the three algorithms are not very large, about two meters."}
    - {ref: Table 2, method: secant, metric: ate_m, area: B, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: secant, metric: ate_m, area: C, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - {ref: Table 2, method: secant, metric: ate_m, area: D, absent: true, quote: "TABLE 2. Comparison of average translation errors of three algorithms in different areas."}
    - ref: Table 2
      method: csm
      metric: ate_max_m
      range: [40, 50]
      quote: The maximum translation error of the map constructed by CSM method is about 40 to 50 meters.
    - ref: Table 2
      method: imu_csm
      metric: ate_m
      range: [2, 3]
      quote: >-
        the positioning accuracy of the IMU-aided CSM method is much better than that of the CSM
        method, but the long-term use of IMU still results in a translation error of 2 to 3 meters.
      note: the text names no area; ours is the whole flight's mean.
    - {ref: Table 3, method: csm, metric: are_deg, area: A, value: 2.802}
    - {ref: Table 3, method: csm, metric: are_deg, area: B, value: 19.588}
    - {ref: Table 3, method: csm, metric: are_deg, area: C, value: 2.369}
    - {ref: Table 3, method: csm, metric: are_deg, area: D, value: 11.957}
    - {ref: Table 3, method: imu_csm, metric: are_deg, area: A, value: 1.755}
    - {ref: Table 3, method: imu_csm, metric: are_deg, area: B, value: 3.223}
    - {ref: Table 3, method: imu_csm, metric: are_deg, area: C, value: 1.985}
    - {ref: Table 3, method: imu_csm, metric: are_deg, area: D, value: 3.933}
    - {ref: Table 3, method: secant, metric: are_deg, area: A, value: 1.003}
    - {ref: Table 3, method: secant, metric: are_deg, area: B, value: 0.996}
    - {ref: Table 3, method: secant, metric: are_deg, area: C, value: 0.335}
    - {ref: Table 3, method: secant, metric: are_deg, area: D, value: 0.856}
    - ref: Table 4
      absent: true
      quote: Table 4 shows the time of calculation and map building of three algorithms for pose estimation.
      note: Table 4's cells are not in the text.
    - {ref: Table 4, method: csm, metric: time_s, absent: true, quote: "TABLE 4. Comparison of calculation and mapping time of three algorithms."}
    - {ref: Table 4, method: imu_csm, metric: time_s, absent: true, quote: "TABLE 4. Comparison of calculation and mapping time of three algorithms."}
    - {ref: Table 4, method: secant, metric: time_s, absent: true, quote: "TABLE 4. Comparison of calculation and mapping time of three algorithms."}
    - ref: Table 4
      method: secant
      metric: frame_ms
      at_most: 100
      quote: >-
        when the processing time of each frame is less than the sampling interval of lidar, that
        is 0.1s, the real-time processing level can be reached. [...] As shown in Table 4, t is
        the time of positioning and map update, and our algorithm can guarantee the real-time
        requirements of positioning.
      note: the paper's real-time bound, 0.1 s = 100 ms per frame.
