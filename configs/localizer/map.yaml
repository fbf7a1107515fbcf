# Prior-map building (spanbench map --config): wire/tower separation, clustering, Sec. III-B fit.
# Every key is optional; these are the defaults.
ground_cell_m: 10.0        # local ground = lowest point in the 3x3 cells around a point
min_wire_height_m: 4.0     # wire points sit at least this high above ground
column_cell_m: 2.0         # tower columns: filled from low to high (lattice legs: 2 m)
column_bin_m: 1.0
column_min_fill: 0.5
column_min_extent_m: 6.0
tower_margin_m: 1.0
neighbour_radius_m: 2.0    # PCA neighbourhood (spans a 0.4 m bundle by far more along the wire)
min_neighbours: 2
max_neighbours: 1000
min_linearity: 0.8
max_inclination_deg: 40.0
cluster_radius_m: 0.6       # > bundle spacing: one group per phase, split in wire_bundle.cpp
merge_lateral_m: 0.5
merge_height_m: 0.1        # RMS of one quadratic through group + fragment
merge_gap_m: 150.0
bundle_min_spacing_m: 0.25 # sub-conductor peaks in the cross-section at least this far apart
bundle_min_peak: 0.25      # with at least this fraction of the highest peak
min_wire_points: 30
min_wire_length_m: 20.0
fit:
  error_threshold_m: 0.1   # degree stops once S < this; Sec. III-B's E_T: 0.001 (wire_fit.hpp)
  max_degree: 9            # 10 coefficients = 120 bytes
  min_relative_gain: 0.02
tower_reach_m: 15.0        # a conductor hangs from tower to tower: in line within the arms' reach,
min_span_fraction: 0.5     # covering half the span at least,
min_catenary_m: 500.0      # with a strung wire's catenary parameter a = H / (m g), whatever the
max_catenary_m: 10000.0    # span: >= 6 % of an ACSR's strength, <= half a steel shield wire's
string_max_m: 8.0          # tension strings lie in line with the conductor up to this far,
string_min_spread_m: 0.05  # but their sheds spread returns wider than a bare conductor's
tower_voxel_m: 0.3
content: full              # paper: tower points + wires (Sec. III); full: + ground, trees, residue
min_tower_point_height_m: 1.0  # paper: tower points this far above the ground (as the columns)
