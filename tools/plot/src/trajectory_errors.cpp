#include <algorithm>
#include <cmath>

#include "spanbench/plot/error_plot.hpp"

namespace spanbench::plot {

std::vector<double> DistanceAlong(const std::vector<io::StampedPose>& groundtruth) {
    std::vector<double> d(groundtruth.size(), 0.0);
    for (std::size_t i = 1; i < groundtruth.size(); ++i) {
        d[i] =
            d[i - 1] + (groundtruth[i].T.translation() - groundtruth[i - 1].T.translation()).norm();
    }
    return d;
}

ErrorSeries ComputeErrors(const std::vector<io::StampedPose>& groundtruth, const Estimate& estimate,
                          double tolerance_s) {
    ErrorSeries out;
    out.name = estimate.name;
    const std::vector<double> along = DistanceAlong(groundtruth);
    auto before = [](const io::StampedPose& p, double t) { return p.t < t; };
    for (const io::StampedPose& e : estimate.poses) {
        // Nearest ground-truth time: the first at or after e.t, or the one before it.
        const auto after = std::lower_bound(groundtruth.begin(), groundtruth.end(), e.t, before);
        auto it = after;
        if (after != groundtruth.begin() &&
            (after == groundtruth.end() || e.t - std::prev(after)->t < after->t - e.t)) {
            it = std::prev(after);
        }
        if (it == groundtruth.end() || std::abs(it->t - e.t) > tolerance_s) {
            ++out.unmatched;
            continue;
        }
        const io::StampedPose& g = *it;
        out.distance_m.push_back(along[static_cast<std::size_t>(it - groundtruth.begin())]);
        out.translation_m.push_back((e.T.translation() - g.T.translation()).norm());
        const Eigen::AngleAxisd delta(e.T.linear().transpose() * g.T.linear());
        out.rotation_deg.push_back(std::abs(delta.angle()) * 180.0 / M_PI);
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
