// The pose correction from all wires of one scan (Sec. IV-D, Sec. V key frames): each matched
// secant fixes the position along its wire; the wire's plane fixes lateral position and height.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "secant_conductor.hpp"
#include "spanbench/localizer/secant.hpp"

namespace spanbench::localizer {
namespace {

double Median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Plane coordinates (x', y', z) of a map point for wire w.
Eigen::Vector3d ToPlane(const WireModel& w, const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = RotateToWirePlane(w.yaw(), p.head<2>());
    return {q.x(), q.y(), p.z()};
}

// One map wire's plane for the key frame's gating, computed once per key frame: Eq. (2)'s
// rotation, the lateral offset and the usable range along the span. The same arithmetic as
// ToPlane and WireModel::Lateral (the same numbers) without their atan2, sin and cos per point.
struct GatePlane {
    double c = 1.0, s = 0.0, lateral = 0.0, y_lo = 0.0, y_hi = 0.0;
};

std::vector<GatePlane> GatePlanes(const PriorMap& map, double end_margin) {
    std::vector<GatePlane> out;
    for (const WireModel& w : map.wires) {
        const double yaw = w.yaw();
        // Away from the curve's ends: near a tower, insulators and steel sit within the gate.
        out.push_back({std::cos(yaw), std::sin(yaw), w.Lateral(), w.curve_a.x() + end_margin,
                       w.curve_b.x() - end_margin});
    }
    return out;
}

// Index of the map wire whose curve is nearest to p within the gate, or -1. A wire whose plane
// is a gate or more away across (|dx| <= hypot(dx, dz)) needs no height: most of a scan (ground,
// trees) is discarded by two products per wire.
int NearestWire(const PriorMap& map, const std::vector<GatePlane>& planes, const Eigen::Vector3d& p,
                double gate) {
    int best = -1;
    double best_d = gate;
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const GatePlane& g = planes[i];
        const double y = g.s * p.x() + g.c * p.y();
        if (y < g.y_lo || y > g.y_hi) continue;
        const double dx = (g.c * p.x() - g.s * p.y()) - g.lateral;
        if (std::abs(dx) >= best_d) continue;
        const double d = std::hypot(dx, p.z() - map.wires[i].Height(y));
        if (d < best_d) {
            best_d = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

// Least-squares slope of x' over y' (the line's direction in the wire plane).
double LateralSlope(const std::vector<Eigen::Vector3d>& q) {
    double my = 0, mx = 0;
    for (const auto& p : q) {
        my += p.y();
        mx += p.x();
    }
    my /= q.size();
    mx /= q.size();
    double syy = 0, sxy = 0;
    for (const auto& p : q) {
        syy += (p.y() - my) * (p.y() - my);
        sxy += (p.y() - my) * (p.x() - mx);
    }
    return syy > 0 ? sxy / syy : 0.0;
}

}  // namespace

SecantCorrection EstimateSecantCorrection(const PriorMap& map,
                                          const std::vector<Eigen::Vector3d>& scan_map,
                                          const Eigen::Vector3d& sensor_map,
                                          const SecantConfig& config) {
    SecantCorrection out;
    std::vector<std::vector<Eigen::Vector3d>> assigned(map.wires.size());
    const std::vector<GatePlane> planes = GatePlanes(map, config.end_margin_m);
    for (const Eigen::Vector3d& p : scan_map) {
        const int w = NearestWire(map, planes, p, config.gate_m);
        if (w >= 0) assigned[w].push_back(p);
    }
    // Yaw first: a line long enough shows a yaw error as a lateral drift x'(y'), rotating the
    // scan about the sensor; x'_est ≈ L − sin(ε)(y' − y'_s), so the correction is atan(slope).
    std::vector<double> yaws;
    for (std::size_t i = 0; i < assigned.size(); ++i) {
        if (static_cast<int>(assigned[i].size()) < config.min_points) continue;
        std::vector<Eigen::Vector3d> q;
        for (const auto& p : assigned[i]) q.push_back(ToPlane(map.wires[i], p));
        const auto [lo, hi] = std::minmax_element(
            q.begin(), q.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
        if (hi->y() - lo->y() >= config.min_yaw_extent_m)
            yaws.push_back(std::atan(LateralSlope(q)));
    }
    out.yaw_rad = yaws.empty() ? 0.0 : Median(yaws);
    if (std::abs(out.yaw_rad) > config.max_yaw_deg * M_PI / 180.0) return out;
    out.yaw_ok = !yaws.empty();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(out.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();

    // Then translation: along the wire from the secant match, across and up from its plane, in
    // the frame of the wire with the most points (the span's direction).
    std::size_t ref = 0;
    for (std::size_t i = 0; i < assigned.size(); ++i) {
        if (assigned[i].size() > assigned[ref].size()) ref = i;
    }
    const double ref_yaw = map.wires.empty() ? 0.0 : map.wires[ref].yaw();
    std::vector<double> along, lateral, vertical;
    for (std::size_t i = 0; i < assigned.size(); ++i) {
        const WireModel& w = map.wires[i];
        std::vector<Eigen::Vector3d> all;
        for (const auto& p : assigned[i])
            all.push_back(ToPlane(w, sensor_map + R * (p - sensor_map)));
        // One conductor of a bundle, the one this map wire is (not the bundle's average).
        const std::vector<Eigen::Vector3d> q =
            NearestConductor(w, all, config.conductor_link_m, config.min_points);
        const std::optional<Secant> found = ExtractSecant(q, config);
        if (!found) continue;
        const Secant& secant = *found;
        const SecantMatch match = MatchSecant(w, secant, config);
        if (!match.ok) continue;
        double mean_x = 0.0;
        for (const auto& p : q) mean_x += p.x();
        mean_x /= q.size();
        const Eigen::Vector2d shift = 0.5 * (match.e0 + match.e1 - secant.t0 - secant.t1);
        const Eigen::Vector2d d_xy =
            RotateFromWirePlane(w.yaw(), Eigen::Vector2d(w.Lateral() - mean_x, shift.x()));
        const Eigen::Vector2d d_ref = RotateToWirePlane(ref_yaw, d_xy);
        lateral.push_back(d_ref.x());
        along.push_back(d_ref.y());
        vertical.push_back(shift.y());
        out.error_rad = std::max(out.error_rad, std::abs(match.error_rad));
        ++out.wires_matched;
    }
    if (out.wires_matched == 0) return out;
    // Each axis is gated on its own: a pitch-biased along-span part (a·δθ) must not veto a good
    // lateral or vertical one.
    out.wire_frame = Eigen::Vector3d(Median(along), Median(lateral), Median(vertical));
    out.along_ok = std::abs(out.wire_frame.x()) <= config.max_along_m;
    out.lateral_ok = std::abs(out.wire_frame.y()) <= config.max_lateral_m;
    out.vertical_ok = std::abs(out.wire_frame.z()) <= config.max_vertical_m;
    const Eigen::Vector2d d_xy =
        RotateFromWirePlane(ref_yaw, Eigen::Vector2d(out.lateral_ok ? out.wire_frame.y() : 0.0,
                                                     out.along_ok ? out.wire_frame.x() : 0.0));
    out.translation = Eigen::Vector3d(d_xy.x(), d_xy.y(), out.vertical_ok ? out.wire_frame.z() : 0);
    out.ok = out.along_ok || out.lateral_ok || out.vertical_ok;
    return out;
}

}  // namespace spanbench::localizer
