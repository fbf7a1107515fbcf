// Translation and rotation error against distance along the flight, one curve per estimate,
// tower zones shaded: the figure the closed-loop report embeds.
#pragma once

#include <string>
#include <vector>

#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::plot {

struct Estimate {
    std::string name;                    ///< e.g. "secant" (from estimate_secant.tum)
    std::vector<io::StampedPose> poses;  ///< T_world_lidar
};

/// A stretch of the flight, in distance along the ground truth [m].
struct Interval {
    double begin_m = 0.0;
    double end_m = 0.0;
    std::string label;  ///< e.g. "T2"
};

struct PlotInput {
    std::vector<io::StampedPose> groundtruth;  ///< T_world_lidar at scan starts
    std::vector<Estimate> estimates;
    std::vector<Interval> tower_zones;  ///< shaded; see TowerZoneIntervals
    double match_tolerance_s = 1e-3;    ///< an estimate pose matches the ground truth within this
    std::string title;
    int width_px = 1200;
    int height_px = 800;
};

/// Per-frame errors of one estimate, at the matched ground-truth poses.
struct ErrorSeries {
    std::string name;
    std::vector<double> distance_m;     ///< along the ground truth
    std::vector<double> translation_m;  ///< ‖p_est − p_gt‖
    std::vector<double> rotation_deg;   ///< angle of R_estᵀ R_gt (AngleAxis, not acos)
    int unmatched = 0;  ///< estimate poses with no ground truth within the tolerance
};

/// Cumulative path length of the ground-truth positions [m], one per pose.
std::vector<double> DistanceAlong(const std::vector<io::StampedPose>& groundtruth);

/// Matches by timestamp (nearest ground-truth pose within tolerance_s), no alignment
/// (localization in a known map is absolute). Ground truth must be sorted by time.
ErrorSeries ComputeErrors(const std::vector<io::StampedPose>& groundtruth, const Estimate& estimate,
                          double tolerance_s);

/// Contiguous runs of ground-truth poses inside a tower zone (world.ZoneAt), labelled "T<id>".
std::vector<Interval> TowerZoneIntervals(const worlds::World& world,
                                         const std::vector<io::StampedPose>& groundtruth);

struct ErrorPlotResult {
    std::vector<ErrorSeries> series;   ///< one per estimate, in input order
    std::vector<std::string> skipped;  ///< estimates with no matched pose (not drawn)
};

/// The colour of the i-th estimate in every plot (the renderer's trajectory colours, seven).
const char* EstimateColor(std::size_t i);

/// Writes the two-panel PNG. Throws InputError when no estimate matches the ground truth,
/// PlotError when gnuplot fails.
ErrorPlotResult ErrorPlot(const PlotInput& input, const std::string& png_path);

}  // namespace spanbench::plot
