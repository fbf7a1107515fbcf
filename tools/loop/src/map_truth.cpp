// Reconstructed wires against the world's exact catenaries, on the whole fitted range and on
// the bridged sections (stretches the mapping data missed, filled by the fit: Sec. III-B).
#include <algorithm>
#include <cmath>

#include "spanbench/loop/bound.hpp"
#include "spanbench/loop/map.hpp"
#include "tower_faces.hpp"

namespace spanbench::loop {
namespace {

// Distance from q to the catenary, evaluated at q's horizontal position along the span.
double DistanceToWire(const worlds::Wire& w, const Eigen::Vector3d& q, bool* inside) {
    const worlds::Catenary& c = w.curve;
    const double s = (q.head<2>() - c.p0().head<2>()).dot(c.direction());
    *inside = s >= 0.0 && s <= c.length();
    return (c.Point(std::clamp(s, 0.0, c.length())) - q).norm();
}

// The true wire a reconstructed one matches: its mid-point within 1 m of it, inside the span.
const worlds::Wire* MatchTrueWire(const localizer::WireModel& m, const worlds::World& world) {
    const Eigen::Vector3d mid = m.PointAt(0.5 * (m.curve_a.x() + m.curve_b.x()));
    const worlds::Wire* best = nullptr;
    double best_d = 1.0;
    for (const worlds::Wire& w : world.wires) {
        bool inside = false;
        const double d = DistanceToWire(w, mid, &inside);
        if (inside && d < best_d) best_d = d, best = &w;
    }
    return best;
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
        const worlds::Wire* best = MatchTrueWire(m, world);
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

// The bound's σ per element (bound.hpp). Measured, not the fit's own uncertainty: the fit
// residual S (Eq. 4) is the scatter about the curve, blind to what moves the whole curve — the
// mapping poses' noise, the polynomial's bias against the catenary, bridged sections — so it
// would call a wire good that is not. A wire's error is its curve's distance from the truth in
// the plane across it, so σ per axis = rms / √2; fragments of one true wire pool their samples.
MapElementErrors MeasureMapErrors(const localizer::PriorMap& map, const worlds::World& world,
                                  double tower_normal_search_m) {
    MapElementErrors out;
    std::map<int, std::pair<double, long>> wire_sums;  // true wire -> (Σ e², samples)
    for (const localizer::WireModel& m : map.wires) {
        const worlds::Wire* best = MatchTrueWire(m, world);
        if (!best) continue;
        auto& [sum, n] = wire_sums[static_cast<int>(best - world.wires.data())];
        for (double y = m.curve_a.x(); y <= m.curve_b.x(); y += 1.0) {
            bool inside = false;
            const double e = DistanceToWire(*best, m.PointAt(y), &inside);
            if (inside) sum += e * e, ++n;
        }
    }
    for (const auto& [id, s] : wire_sums) {
        if (s.second > 0) out.wires[id] = std::sqrt(s.first / s.second / 2.0);
    }
    // A tower's (a tree's) common offset: least squares over its map points' signed distances
    // d_i along the true face normals n_i, m̂ = (Σ n nᵀ)⁻¹ Σ n d; σ per axis = |m̂| / √3.
    const TowerFaces faces(world.mesh), tree_faces(world.mesh, true);
    for (const bool trees : {false, true}) {
        if (trees && map.content != localizer::MapContent::kFull) continue;
        const TowerFaces& f = trees ? tree_faces : faces;
        std::map<int, std::pair<Eigen::Matrix3d, Eigen::Vector3d>> normal_sums;
        for (const Eigen::Vector3f& q : map.towers) {
            Eigen::Vector3d n, on_face;
            const int id = f.Nearest(q.cast<double>(), tower_normal_search_m, &n, &on_face);
            if (id < 0) continue;
            auto [it, added] =
                normal_sums.try_emplace(id, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero());
            it->second.first += n * n.transpose();
            it->second.second += n * n.dot(q.cast<double>() - on_face);
        }
        for (const auto& [id, s] : normal_sums) {
            // A direction no face normal sees (a lone flat face) holds no error: regularised.
            const Eigen::Matrix3d N =
                s.first + 1e-9 * s.first.trace() * Eigen::Matrix3d::Identity();
            const Eigen::Vector3d offset = N.ldlt().solve(s.second);
            if (offset.allFinite())
                (trees ? out.trees : out.towers)[id] = offset.norm() / std::sqrt(3.0);
        }
    }
    // The ground (`full` maps): per tile the rms height of the map's points within 1 m of the
    // true terrain and off every tower and tree face, σ along the terrain's normal.
    if (map.content == localizer::MapContent::kFull && world.terrain.nx > 1) {
        std::map<int, std::pair<double, long>> tiles;
        Eigen::Vector3d n;
        for (const Eigen::Vector3f& q : map.towers) {
            const Eigen::Vector3d w = q.cast<double>();
            const double dz = w.z() - world.terrain.Height(w.x(), w.y());
            if (std::abs(dz) > 1.0 || faces.Nearest(w, 1.0, &n) >= 0 ||
                tree_faces.Nearest(w, 1.0, &n) >= 0)
                continue;
            auto& [sum, count] = tiles[GroundTile(w)];
            sum += dz * dz, ++count;
        }
        for (const auto& [tile, s] : tiles) out.ground[tile] = std::sqrt(s.first / s.second);
    }
    return out;
}

}  // namespace spanbench::loop
