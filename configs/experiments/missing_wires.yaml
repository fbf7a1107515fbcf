# Missing wires, in the map and in the live scans separately: sections of every wire removed
# (20 m sections at seeded places) from what the mapping flight sees (map_missing_fraction: the
# prior map is built without them) and, independently, from what the inspection flight sees
# (missing_fraction). report.md draws a heat-map per method (span ATE mean, lost frames) with
# the map's fraction down and the scans' across. 16 grid points, 4 prior maps.
name: missing_wires
conditions: configs/conditions/default.yaml   # realistic (ideal.yaml only as an ablation)
methods: [imu_csm, ndt, gicp, secant, secant_plus, lio]
mapping_frames: 1500
frames: 300
snapshot_frame: -1
grid:
  map_missing_fraction: [0, 0.3, 0.6, 0.9]
  missing_fraction: [0, 0.3, 0.6, 0.9]
