// Building the prior map (Sec. III) from aggregated mapping points: separate wire points from
// tower/terrain geometrically, cluster them per span and conductor, reconstruct each wire
// (Sec. III-B) and keep a voxelized cloud of everything else.
#pragma once

#include <cstdint>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"
#include "spanbench/localizer/wire_fit.hpp"

namespace spanbench::localizer {

struct MapBuildConfig {
    // Ground: the lowest point of each cell (3x3 cells around a point).
    double ground_cell_m = 10.0;
    double min_wire_height_m = 4.0;  ///< wire points sit at least this high above ground
    // Towers (and trees): columns filled with points from low to high. 2 m: a lattice leg's
    // 1 m column holds it for a few metres only (measured: no box over a 50 m tower seen from
    // its side under a straight mapping flight; 3 m boxes eat the wires near the arms).
    double column_cell_m = 2.0;
    double column_bin_m = 1.0;
    double column_min_fill = 0.5;  ///< fraction of occupied height bins
    double column_min_extent_m = 6.0;
    double tower_margin_m = 1.0;  ///< around each tower's footprint box
    // Wire points: locally linear, near-horizontal neighbourhoods.
    double neighbour_radius_m = 2.0;  ///< spans a bundle (0.4 m) by far more along the wire
    int min_neighbours = 2;
    int max_neighbours = 1000;   ///< at most this many nearest within the radius enter the PCA
    double min_linearity = 0.8;  ///< (l1 - l2) / l1 of the neighbourhood covariance
    double max_inclination_deg = 40.0;
    // Clustering per phase (a bundle within the radius), then merging fragments on one curve.
    double cluster_radius_m = 0.6;
    double merge_lateral_m = 0.5;
    double merge_height_m = 0.1;  ///< RMS of one quadratic through group + fragment
    double merge_gap_m = 150.0;   ///< largest along-span gap a merge may bridge
    // Bundles: one group per phase, split in its cross-section (wire_bundle.cpp).
    double bundle_min_spacing_m = 0.25;  ///< sub-conductor peaks at least this far apart
    double bundle_min_peak = 0.25;       ///< of the highest peak's count
    int min_wire_points = 30;
    double min_wire_length_m = 20.0;
    WireFitConfig fit;
    // A conductor hangs from tower to tower (wire_span.cpp).
    double tower_reach_m = 15.0;     ///< cross-arm reach: wire line to tower footprint
    double min_span_fraction = 0.5;  ///< of the tower-to-tower distance the fit must cover
    /// The catenary parameter a = H / (m g) of a strung wire, whatever the span: a conductor
    /// at high temperature still keeps some 6 % of its strength as tension (a >= 500 m for an
    /// ACSR, whose breaking length RTS / (m g) is 7-9 km); no wire is strung above half its
    /// strength, and the longest breaking length strung is a steel shield wire's (about 19 km).
    double min_catenary_m = 500.0;
    double max_catenary_m = 10000.0;
    /// Insulator strings: a tension string lies in line with its conductor for up to 5-6 m
    /// (400 kV double strings; with the yoke and the arm's tip up to string_max_m), but its
    /// sheds (0.25-0.3 m discs) spread the returns 0.1-0.15 m about its axis, where a bare
    /// conductor's lie within its radius (<= 2 cm) plus the vertical share of the range noise
    /// (wire_trim.cpp). Stretches of a wire's ends thicker than string_min_spread_m (RMS of
    /// the height about the fit, per 0.5 m) are not conductor.
    double string_max_m = 8.0;
    double string_min_spread_m = 0.05;
    double tower_voxel_m = 0.3;  ///< voxel of the stored cloud
    MapContent content = MapContent::kFull;
    double min_tower_point_height_m = 1.0;  ///< paper: tower points above the ground only
};

struct MapBuildResult {
    PriorMap map;
    std::vector<std::uint8_t> is_wire;  ///< per input point: assigned to a reconstructed wire
    std::vector<int> wire_index;        ///< per input point: index into map.wires or -1
    std::size_t wire_points = 0;
    std::size_t raw_wire_bytes = 0;  ///< 12 B per wire point (x, y, z floats), as the paper
    int rejected_clusters = 0;       ///< wire-like clusters too small to reconstruct
    int rejected_fragments = 0;      ///< fitted, but not hanging tower to tower (wire_span.cpp)
};

MapBuildResult BuildPriorMap(const std::vector<Eigen::Vector3f>& points,
                             const MapBuildConfig& config);
/// One map per content from the same points: the wires, boxes and separation are found once
/// (they do not depend on the content); each result equals BuildPriorMap's with that content.
std::vector<MapBuildResult> BuildPriorMaps(const std::vector<Eigen::Vector3f>& points,
                                           const MapBuildConfig& config,
                                           const std::vector<MapContent>& contents);

struct SeparationScore {
    double precision = 0.0, recall = 0.0;
    std::size_t true_positive = 0, false_positive = 0, false_negative = 0;
};

/// Precision/recall of predicted wire points against labels (used only for scoring).
SeparationScore ScoreSeparation(const std::vector<std::uint8_t>& predicted,
                                const std::vector<std::uint8_t>& truth);

}  // namespace spanbench::localizer
