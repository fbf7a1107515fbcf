// A bundle's sub-conductors (0.4-0.45 m apart) clustered as one group are split in the
// group's cross-section (x', z - f(y') in the plane of Eq. (2)): peaks of a 2-D histogram seed
// one sub-conductor each; points then go to the nearest sub-conductor's own fit, twice.
#include <algorithm>
#include <cmath>

#include "map_builder_steps.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kCell = 0.05;  // histogram cell [m]
constexpr int kHalf = 20;       // cells each side: +-1 m

// Cross-section offset of world point p from wire w: (x' - lateral, z - f(y')).
Eigen::Vector2d Offset(const WireModel& w, double yaw, double lateral, const Eigen::Vector3f& p) {
    const Eigen::Vector2d r = RotateToWirePlane(yaw, p.head<2>().cast<double>());
    return {r.x() - lateral, p.z() - w.Height(r.y())};
}

std::vector<Eigen::Vector2d> Peaks(const std::vector<Eigen::Vector2d>& off,
                                   const MapBuildConfig& c) {
    const int n = 2 * kHalf + 1;
    std::vector<double> h(n * n, 0.0);
    for (const Eigen::Vector2d& d : off) {
        const int i = int(std::lround(d.x() / kCell)) + kHalf;
        const int j = int(std::lround(d.y() / kCell)) + kHalf;
        for (int di = -1; di <= 1; ++di)  // 3x3 box smoothing
            for (int dj = -1; dj <= 1; ++dj) {
                if (i + di >= 0 && i + di < n && j + dj >= 0 && j + dj < n)
                    h[(i + di) * n + j + dj] += 1.0;
            }
    }
    std::vector<int> order(n * n);
    for (int k = 0; k < n * n; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return h[a] > h[b]; });
    std::vector<Eigen::Vector2d> peaks;
    for (int k : order) {
        if (h[k] < c.bundle_min_peak * h[order[0]] || int(peaks.size()) >= 4) break;
        const Eigen::Vector2d p((k / n - kHalf) * kCell, (k % n - kHalf) * kCell);
        bool apart = true;
        for (const auto& q : peaks) apart = apart && (p - q).norm() >= c.bundle_min_spacing_m;
        if (apart) peaks.push_back(p);
    }
    return peaks;
}

}  // namespace

std::vector<std::vector<int>> SplitBundle(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<int>& group, const WireModel& w,
                                          const MapBuildConfig& c) {
    const double yaw = w.yaw(), lateral = w.Lateral();
    std::vector<Eigen::Vector2d> off;
    for (int i : group) off.push_back(Offset(w, yaw, lateral, points[i]));
    std::vector<Eigen::Vector2d> peaks = Peaks(off, c);
    if (peaks.size() < 2) return {group};
    std::vector<int> sub(group.size(), 0);
    for (std::size_t k = 0; k < group.size(); ++k) {
        double best = 1e300;
        for (int p = 0; p < int(peaks.size()); ++p) {
            const double d = (off[k] - peaks[p]).squaredNorm();
            if (d < best) best = d, sub[k] = p;
        }
    }
    // Each sub-conductor its own curve; points to the nearest curve (k-curves, two rounds).
    for (int round = 0; round < 2; ++round) {
        std::vector<WireModel> fits;
        for (int p = 0; p < int(peaks.size()); ++p) {
            std::vector<Eigen::Vector3d> pts;
            for (std::size_t k = 0; k < group.size(); ++k) {
                if (sub[k] == p) pts.push_back(points[group[k]].cast<double>());
            }
            const WireFitResult f = FitWire(pts, c.fit);
            if (f.ok) fits.push_back(f.model);
        }
        if (fits.size() < 2) return {group};
        sub.assign(group.size(), 0);
        for (std::size_t k = 0; k < group.size(); ++k) {
            double best = 1e300;
            for (int p = 0; p < int(fits.size()); ++p) {
                const Eigen::Vector2d d =
                    Offset(fits[p], fits[p].yaw(), fits[p].Lateral(), points[group[k]]);
                if (d.squaredNorm() < best) best = d.squaredNorm(), sub[k] = p;
            }
        }
        peaks.resize(fits.size());
    }
    std::vector<std::vector<int>> out(peaks.size());
    for (std::size_t k = 0; k < group.size(); ++k) out[sub[k]].push_back(group[k]);
    return out;
}

}  // namespace spanbench::localizer
