// Reconstructed wires against the world's exact catenaries, on the whole fitted range and on
// the bridged sections (stretches the mapping data missed, filled by the fit: Sec. III-B).
#include <algorithm>
#include <cmath>

#include "spanbench/loop/map.hpp"

namespace spanbench::loop {
namespace {

// Distance from q to the catenary, evaluated at q's horizontal position along the span.
double DistanceToWire(const worlds::Wire& w, const Eigen::Vector3d& q, bool* inside) {
    const worlds::Catenary& c = w.curve;
    const double s = (q.head<2>() - c.p0().head<2>()).dot(c.direction());
    *inside = s >= 0.0 && s <= c.length();
    return (c.Point(std::clamp(s, 0.0, c.length())) - q).norm();
}

}  // namespace

WireTruthReport CompareWithWorld(const localizer::MapBuildResult& r,
                                 const std::vector<Eigen::Vector3f>& points,
                                 const worlds::World& world) {
    WireTruthReport out;
    double sum = 0.0, bridged_sum = 0.0;
    long n = 0, bridged_n = 0;
    for (std::size_t i = 0; i < r.map.wires.size(); ++i) {
        const localizer::WireModel& m = r.map.wires[i];
        out.fit_error_max_m = std::max(out.fit_error_max_m, m.fit_error_m);
        const Eigen::Vector3d mid = m.PointAt(0.5 * (m.curve_a.x() + m.curve_b.x()));
        const worlds::Wire* best = nullptr;
        double best_d = 1.0;  // a match must lie within 1 m
        for (const worlds::Wire& w : world.wires) {
            bool inside = false;
            const double d = DistanceToWire(w, mid, &inside);
            if (inside && d < best_d) best_d = d, best = &w;
        }
        if (!best) {
            ++out.unmatched;
            continue;
        }
        ++out.matched;
        out.matched_shield += best->label == worlds::Label::kShieldWire;
        // Gaps >= 5 m between consecutive wire points along y' are bridged sections.
        std::vector<double> ys;
        for (std::size_t k = 0; k < points.size(); ++k) {
            if (r.wire_index[k] != int(i)) continue;
            ys.push_back(
                localizer::RotateToWirePlane(m.yaw(), points[k].head<2>().cast<double>()).y());
        }
        std::sort(ys.begin(), ys.end());
        std::vector<std::pair<double, double>> gaps;
        for (std::size_t k = 1; k < ys.size(); ++k) {
            if (ys[k] - ys[k - 1] >= 5.0) gaps.emplace_back(ys[k - 1], ys[k]);
        }
        out.bridged_sections += int(gaps.size());
        for (const auto& g : gaps) out.bridged_length_m += g.second - g.first;
        for (double y = m.curve_a.x(); y <= m.curve_b.x(); y += 1.0) {
            bool inside = false;
            const double e = DistanceToWire(*best, m.PointAt(y), &inside);
            if (!inside) continue;
            sum += e, ++n;
            out.error_max_m = std::max(out.error_max_m, e);
            for (const auto& g : gaps) {
                if (y > g.first && y < g.second) {
                    bridged_sum += e, ++bridged_n;
                    out.bridged_error_max_m = std::max(out.bridged_error_max_m, e);
                }
            }
        }
    }
    out.error_mean_m = n ? sum / n : 0.0;
    out.bridged_error_mean_m = bridged_n ? bridged_sum / bridged_n : 0.0;
    return out;
}

}  // namespace spanbench::loop
