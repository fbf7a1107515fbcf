# Where do the wire methods fail? The demo's pass (towers 0-2 at 36 km/h, `paper` map) flown at
# every height offset from the outer phase's catenary (-10 below .. +10 m above) and lateral
# offset from it (10 .. 30 m; the mapping pass flies 20 m beside, 6 m below). report.md draws a
# heat-map per method: span ATE mean and lost frames, failures marked. 25 grid points, one seed;
# the first 500 frames (the 5 s hold, then 45 s: T0, span S0, T1, into S1) keep it affordable.
name: observability
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
methods: [imu_csm, gicp, secant, secant_plus, lio]
map_content: paper
frames: 500
snapshot_frame: -1
grid:
  height_offset_m: [-10, -5, 0, 5, 10]
  lateral_offset_m: [10, 15, 20, 25, 30]
