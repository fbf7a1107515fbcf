// Sec. IV-A to IV-D: secant extraction, parameterization and bisection matching.
#include <algorithm>
#include <cmath>

#include "spanbench/localizer/secant.hpp"

namespace spanbench::localizer {

Secant MakeSecant(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    Secant s;
    s.t0 = a.x() <= b.x() ? a : b;
    s.t1 = a.x() <= b.x() ? b : a;
    s.d = s.t1.x() - s.t0.x();                            // Eq. (9)
    s.k = s.d > 0.0 ? (s.t1.y() - s.t0.y()) / s.d : 0.0;  // Eq. (9)
    return s;
}

double SecantError(double k_predicted, double k_target) {
    return std::atan((k_predicted - k_target) / (1.0 + k_predicted * k_target));  // Eq. (11)
}

SecantMatch MatchSecant(const WireModel& wire, const Secant& target, const SecantConfig& config) {
    SecantMatch m;
    const double y_a = wire.curve_a.x(), y_b = wire.curve_b.x();
    const double d = target.d;
    if (!(d > 0.0) || d > y_b - y_a) {
        m.why = "secant longer than the map curve";
        return m;
    }
    // k(y): slope of the map secant from y to y + d, Eq. (10); monotonic along a sagging wire.
    auto slope = [&](double y) { return (wire.Height(y + d) - wire.Height(y)) / d; };
    double lo = y_a, hi = y_b - d;
    const double k_lo = slope(lo), k_hi = slope(hi);  // k_AA', k_BB'
    if (target.k < std::min(k_lo, k_hi) || target.k > std::max(k_lo, k_hi)) {
        m.why = "slope outside [k_AA', k_BB']";
        return m;
    }
    const bool rising = k_hi >= k_lo;
    double y = 0.5 * (lo + hi);
    for (m.iterations = 1; m.iterations <= config.max_iterations; ++m.iterations) {
        y = 0.5 * (lo + hi);  // Eq. (14): centre between the bracketing secants
        const double k = slope(y);
        m.error_rad = SecantError(k, target.k);
        if (std::abs(m.error_rad) < config.error_threshold_rad) break;
        ((k < target.k) == rising ? lo : hi) = y;
    }
    m.iterations = std::min(m.iterations, config.max_iterations);
    m.e0 = Eigen::Vector2d(y, wire.Height(y));
    m.e1 = Eigen::Vector2d(y + d, wire.Height(y + d));
    m.ok = std::abs(m.error_rad) < config.error_threshold_rad;
    if (!m.ok) m.why = "bisection did not converge";
    return m;
}

std::optional<Secant> ExtractSecant(const std::vector<Eigen::Vector3d>& points,
                                    const SecantConfig& config) {
    if (static_cast<int>(points.size()) < config.min_points) return std::nullopt;
    // Distance propagation along the line: sorted by y', a gap above T_distance ends a line;
    // the line with the most points is kept (Sec. IV-A steps (1)–(3)).
    std::vector<Eigen::Vector3d> sorted = points;
    std::sort(sorted.begin(), sorted.end(),
              [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.y() < b.y(); });
    std::size_t best_first = 0, best_count = 0, first = 0;
    for (std::size_t i = 1; i <= sorted.size(); ++i) {
        const bool linked =
            i < sorted.size() && (sorted[i] - sorted[i - 1]).norm() < config.propagation_distance_m;
        if (linked) continue;
        if (i - first > best_count) {
            best_first = first;
            best_count = i - first;
        }
        first = i;
    }
    const std::size_t best_last = best_first + best_count - 1;
    if (static_cast<int>(best_count) < config.min_points) return std::nullopt;
    // Steps (4)–(5): extreme points, then the centroid of each one's neighbours.
    auto centroid = [&](const Eigen::Vector3d& extreme) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int count = 0;
        for (std::size_t i = best_first; i <= best_last; ++i) {
            if ((sorted[i] - extreme).norm() <= config.endpoint_radius_m) {
                sum += sorted[i];
                ++count;
            }
        }
        return Eigen::Vector3d(sum / count);
    };
    const Eigen::Vector3d a = centroid(sorted[best_first]);
    const Eigen::Vector3d b = centroid(sorted[best_last]);
    const Secant secant = MakeSecant({a.y(), a.z()}, {b.y(), b.z()});
    if (secant.d < config.min_length_m) return std::nullopt;
    return secant;
}

}  // namespace spanbench::localizer
