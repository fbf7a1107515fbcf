# Prior-map building (spanbench map --config): wire/tower separation, clustering, Sec. III-B fit.
# Every key is optional; these are the defaults.
ground_cell_m: 10.0        # local ground = lowest point in the 3x3 cells around a point
min_wire_height_m: 4.0     # wire points sit at least this high above ground
column_cell_m: 1.0         # tower columns: filled from low to high
column_bin_m: 1.0
column_min_fill: 0.5
column_min_extent_m: 6.0
tower_margin_m: 1.0
neighbour_radius_m: 2.0    # PCA neighbourhood (spans a 0.4 m bundle by far more along the wire)
min_neighbours: 2
max_neighbours: 1000
min_linearity: 0.8
max_inclination_deg: 40.0
cluster_radius_m: 0.25
merge_lateral_m: 0.15
merge_height_m: 0.1        # RMS of one quadratic through group + fragment
merge_gap_m: 150.0
min_wire_points: 30
min_wire_length_m: 20.0
fit:
  error_threshold_m: 0.1   # degree stops once S < this; Sec. III-B's E_T: 0.001 (wire_fit.hpp)
  max_degree: 9            # 10 coefficients = 120 bytes
  min_relative_gain: 0.02
tower_voxel_m: 0.3
