// Insulator strings off a wire's ends: a tension tower's string lies in line with the
// conductor, so clustering and the fit take it for the conductor's last metres. Its sheds
// give it away: returns spread over the discs' radius about the string's axis, where a bare
// conductor's lie within a few centimetres of the fitted curve.
#include <algorithm>
#include <cmath>

#include "map_builder_steps.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kStretch = 0.5;  // along the wire [m]: two sheds or more
constexpr int kMinPoints = 3;     // a stretch with fewer returns decides nothing
// A stretch is a string's when it spreads this much more than the wire's interior: the
// interior's RMS (footprint, range noise, survey error; 3-6 cm measured) estimated over a
// stretch of 20 returns scatters by 1/sqrt(40) of itself, so 1.5x is beyond 3 of its sigmas.
constexpr double kSpreadOverInterior = 1.5;

// From the end (distances `along`, heights about the fit `dz`): the contiguous stretches,
// within `reach`, that spread beyond `spread`, up to the first one that does not; returns how
// far they reach (0: none).
double ThickReach(const std::vector<double>& along, const std::vector<double>& dz, double reach,
                  double spread) {
    const int n = int(std::ceil(reach / kStretch));
    std::vector<double> sum(n, 0.0);
    std::vector<int> count(n, 0);
    for (std::size_t k = 0; k < along.size(); ++k) {
        const int b = int(along[k] / kStretch);
        if (along[k] < 0.0 || b >= n) continue;
        sum[b] += dz[k] * dz[k];
        ++count[b];
    }
    double out = 0.0;
    for (int b = 0; b < n; ++b) {
        if (count[b] < kMinPoints) continue;
        if (sum[b] / count[b] <= spread * spread) break;
        out = (b + 1) * kStretch;
    }
    return out;
}

}  // namespace

std::vector<int> TrimStringEnds(const std::vector<Eigen::Vector3f>& points,
                                const std::vector<int>& group, const WireModel& w,
                                const MapBuildConfig& c) {
    if (c.string_max_m <= 0.0 || group.empty()) return group;
    const double yaw = w.yaw();
    std::vector<double> y(group.size()), dz(group.size());
    for (std::size_t k = 0; k < group.size(); ++k) {
        const Eigen::Vector3f& p = points[group[k]];
        y[k] = RotateToWirePlane(yaw, p.head<2>().cast<double>()).y();
        dz[k] = p.z() - w.Height(y[k]);
    }
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    const double y_lo = *lo, y_hi = *hi;
    const double reach = std::min(c.string_max_m, 0.25 * (y_hi - y_lo));
    std::vector<double> from_lo(y.size()), from_hi(y.size());
    double interior = 0.0;
    int inside = 0;
    for (std::size_t k = 0; k < y.size(); ++k) {
        from_lo[k] = y[k] - y_lo;
        from_hi[k] = y_hi - y[k];
        if (from_lo[k] > reach && from_hi[k] > reach) interior += dz[k] * dz[k], ++inside;
    }
    if (inside < kMinPoints) return group;
    const double spread =
        std::max(c.string_min_spread_m, kSpreadOverInterior * std::sqrt(interior / inside));
    const double cut_lo = ThickReach(from_lo, dz, reach, spread);
    const double cut_hi = ThickReach(from_hi, dz, reach, spread);
    if (cut_lo == 0.0 && cut_hi == 0.0) return group;
    std::vector<int> kept;
    for (std::size_t k = 0; k < group.size(); ++k) {
        if (from_lo[k] >= cut_lo && from_hi[k] >= cut_hi) kept.push_back(group[k]);
    }
    return kept;
}

}  // namespace spanbench::localizer
