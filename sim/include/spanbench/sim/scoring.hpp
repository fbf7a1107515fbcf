// Scoring an estimated trajectory against ground truth, as evo / the TUM benchmark / the KITTI
// devkit do: no alignment (localization in a known map is absolute), rotation error = angle of
// R_estᵀ R_gt, frames split into tower and span zones.
#pragma once

#include <string>
#include <vector>

#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

struct ErrorStats {
    double mean = 0.0;
    double rmse = 0.0;
    double max = 0.0;
    int count = 0;
};

struct FrameError {
    double t = 0.0;
    double distance_m = 0.0;  ///< travelled along the whole ground truth up to this frame
    double trans_m = 0.0;     ///< ‖p_est − p_gt‖
    double along_m = 0.0;     ///< |error · span direction| (the secant method's weak axis)
    double lateral_m = 0.0;   ///< |horizontal error across the span|
    double vertical_m = 0.0;  ///< |error · up|
    double rot_deg = 0.0;     ///< angle of R_estᵀ R_gt
    double speed_mps = 0.0;   ///< ground-truth speed at this frame
    worlds::Zone zone;
};

/// The paper's areas (Tables 2–3): the zones in flight order, named A, B, C, ...
struct AreaScore {
    std::string name;   ///< "A", "B", ...
    worlds::Zone zone;  ///< which tower or span zone
    ErrorStats ate, are;
};

struct ScoreOptions {
    double max_dt_s = 1e-3;  ///< largest stamp difference for a ground-truth match
    std::vector<double> segment_lengths_m = {10, 20, 50, 100, 200, 400};  ///< KITTI-style drift
    /// Frames whose ground-truth speed is within cruise_tolerance of this are "at cruise"
    /// (the ramps are scored apart); 0: the largest ground-truth speed of the flight.
    double cruise_speed_mps = 0.0;
    double cruise_tolerance = 0.05;
};

struct Score {
    std::vector<FrameError> frames;
    ErrorStats ate_all, ate_tower, ate_span;  ///< translation [m]
    ErrorStats are_all, are_tower, are_span;  ///< rotation [deg]
    ErrorStats along_span;                    ///< along-span translation in span zones [m]
    /// The translation error split along the span, across it (horizontal) and vertically, per
    /// zone: all, tower, span [m].
    ErrorStats along[3], lateral[3], vertical[3];
    std::vector<AreaScore> areas;       ///< zones in flight order
    ErrorStats ate_cruise, are_cruise;  ///< frames at cruise speed only
    double trans_err_pct = 0.0;         ///< KITTI drift, translation %
    double rot_err_deg_per_100m = 0.0;  ///< KITTI drift, rotation
    int unmatched = 0;                  ///< estimates with no ground truth within max_dt_s
};

/// Cumulative path length at each pose [m].
std::vector<double> DistanceTravelled(const std::vector<io::StampedPose>& poses);

/// Matches each estimate to the ground-truth pose with the nearest stamp (within max_dt_s).
/// `world` supplies the zones; without it every frame counts as a span frame.
Score ScoreTrajectory(const std::vector<io::StampedPose>& groundtruth,
                      const std::vector<io::StampedPose>& estimate, const worlds::World* world,
                      const ScoreOptions& options = {});

}  // namespace spanbench::sim
