#include <algorithm>
#include <cmath>

#include "spanbench/plot/error_plot.hpp"
#include "spanbench/sim/scoring.hpp"

namespace spanbench::plot {

std::vector<double> DistanceAlong(const std::vector<io::StampedPose>& groundtruth) {
    return sim::DistanceTravelled(groundtruth);
}

ErrorSeries ComputeErrors(const std::vector<io::StampedPose>& groundtruth, const Estimate& estimate,
                          double tolerance_s) {
    sim::ScoreOptions options;
    options.max_dt_s = tolerance_s;
    const sim::Score score = sim::ScoreTrajectory(groundtruth, estimate.poses, nullptr, options);
    ErrorSeries out;
    out.name = estimate.name;
    out.unmatched = score.unmatched;
    for (const sim::FrameError& f : score.frames) {
        out.distance_m.push_back(f.distance_m);
        out.translation_m.push_back(f.trans_m);
        out.rotation_deg.push_back(f.rot_deg);
    }
    return out;
}

std::vector<Interval> TowerZoneIntervals(const worlds::World& world,
                                         const std::vector<io::StampedPose>& groundtruth) {
    const std::vector<double> along = DistanceAlong(groundtruth);
    std::vector<Interval> out;
    int current = -1;  // tower id of the open interval, -1 = none
    for (std::size_t i = 0; i < groundtruth.size(); ++i) {
        const worlds::Zone z = world.ZoneAt(groundtruth[i].T.translation().head<2>());
        const int tower = z.kind == worlds::Zone::Kind::kTower ? z.index : -1;
        if (tower != current && tower >= 0) {
            out.push_back({along[i], along[i], "T" + std::to_string(tower)});
        }
        if (tower >= 0) out.back().end_m = along[i];
        current = tower;
    }
    return out;
}

}  // namespace spanbench::plot
