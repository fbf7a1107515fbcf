// secant_plus's tower acquisition: a 1-D search of the posterior cost (tower_search.hpp).
#include "tower_search.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace spanbench::localizer {
namespace {

constexpr int kMaxHalfSteps = 40;        // candidates per side
constexpr std::size_t kMaxPoints = 200;  // evenly thinned, deterministic
constexpr int kMinPoints = 10;

// Does p + s u, |s| <= half, pass through box b grown by margin (slab test)?
bool SweptIntoBox(const Eigen::Vector3d& p, const Eigen::Vector3d& u, double half,
                  const TowerBox& b, double margin) {
    double t0 = -half, t1 = half;
    for (int k = 0; k < 3; ++k) {
        const double lo = b.min[k] - margin - p[k], hi = b.max[k] + margin - p[k];
        if (std::abs(u[k]) < 1e-12) {
            if (lo > 0.0 || hi < 0.0) return false;
            continue;
        }
        const double a = lo / u[k], z = hi / u[k];
        t0 = std::max(t0, std::min(a, z));
        t1 = std::min(t1, std::max(a, z));
    }
    return t0 <= t1;
}

}  // namespace

bool TowerSearchWanted(const Eigen::Matrix3d& P_pos, const WireAidConfig& c) {
    const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
                              0.5 * (P_pos + P_pos.transpose()), Eigen::EigenvaluesOnly)
                              .eigenvalues()(2);
    return std::sqrt(std::max(lambda, 0.0)) > c.plane_radius_m / 3.0;
}

TowerSearch SearchTowerShift(const NominalState& x_pred, const Eigen::Matrix3d& P_pos,
                             const std::vector<BodyPoint>& pts, const std::vector<int>& wire_of,
                             const MapFeatures& map, const WireAidConfig& c) {
    TowerSearch out;
    if (map.planes.empty() || !TowerSearchWanted(P_pos, c)) return out;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (P_pos + P_pos.transpose()));
    const double lambda = es.eigenvalues()(2), sigma = std::sqrt(std::max(lambda, 0.0));
    const Eigen::Vector3d u = es.eigenvectors().col(2);
    const double chi2 = c.plane_gate_chi2, half = std::sqrt(chi2) * sigma;
    const int steps = std::min(kMaxHalfSteps, int(std::ceil(half / (c.plane_radius_m / 4.0))));
    const double step = half / steps;

    std::vector<Eigen::Vector3d> world;  // the points near a tower at the prediction
    std::vector<double> var;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const BodyPoint& b = pts[i];
        if (i < wire_of.size() && wire_of[i] >= 0) continue;
        const Eigen::Vector3d p = x_pred.R * b.p + x_pred.p;
        // Only points the search's shifts can carry into a tower box (clutter beside a tower
        // is no evidence); no boxes: the whole cloud is tower-like.
        const bool reach = std::any_of(map.boxes.begin(), map.boxes.end(), [&](const TowerBox& t) {
            return SweptIntoBox(p, u, half, t, c.plane_radius_m);
        });
        if (!map.boxes.empty() && !reach) continue;
        world.push_back(p);
        var.push_back(b.variance + 0.25 * map.cloud_voxel_m * map.cloud_voxel_m);
    }
    if (int(world.size()) < kMinPoints) return out;
    const std::size_t n = std::min(world.size(), kMaxPoints);

    // The inliers' vertical spread against half the ring spacing at their mean range.
    struct Spread {
        double z_min = 1e300, z_max = -1e300, range_sum = 0.0;
    };
    const auto cost_at = [&](double shift, int* inliers = nullptr, Spread* spread = nullptr) {
        double sum = shift * shift / lambda;
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t i = j * world.size() / n;
            const double d2 =
                map.planes.NearestSquared(world[i] + shift * u, std::sqrt(chi2 * var[i]));
            sum += std::min(d2 / var[i], chi2);
            if (inliers && d2 < chi2 * var[i]) {
                ++*inliers;
                if (spread) {
                    spread->z_min = std::min(spread->z_min, world[i].z());
                    spread->z_max = std::max(spread->z_max, world[i].z());
                    spread->range_sum += (world[i] - x_pred.p).norm();
                }
            }
        }
        return sum;
    };
    std::vector<double> cost(std::size_t(2 * steps + 1));
    for (int k = -steps; k <= steps; ++k) cost[std::size_t(k + steps)] = cost_at(k * step);
    out.searched = true;
    // The basins: the grid's best candidate (ties: nearest the prediction) and every interior
    // minimum walled by more than chi2 on both sides (flat stretches, where points lie on
    // surfaces along u, tell nothing along it and are no basin), lowest first. A basin is as
    // narrow as a point's gate (sqrt(chi2 v), ~0.3 m) and the grid may miss its floor by half a
    // step, which N points turn into N times the cost: each is refined on a grid of step / 8.
    int best_k = 0;
    for (int k = -steps; k <= steps; ++k) {
        const double a = cost[std::size_t(k + steps)], b = cost[std::size_t(best_k + steps)];
        if (a < b || (a == b && std::abs(k) < std::abs(best_k))) best_k = k;
    }
    std::vector<int> minima = {best_k};
    for (int k = 1 - steps; k < steps; ++k) {
        const std::size_t i = std::size_t(k + steps);
        if (k != best_k && cost[i - 1] - cost[i] > chi2 && cost[i + 1] - cost[i] > chi2) {
            minima.push_back(k);
        }
    }
    std::sort(minima.begin() + 1, minima.end(), [&](int a, int b) {
        return cost[std::size_t(a + steps)] < cost[std::size_t(b + steps)];
    });
    const auto refine = [&](int k, double* at) {
        double best = cost[std::size_t(k + steps)];
        *at = k * step;
        for (int j = -4; j <= 4; ++j) {
            const double v = j == 0 ? best : cost_at((k + j / 8.0) * step);
            if (v < best) best = v, *at = (k + j / 8.0) * step;
        }
        return best;
    };
    // The lowest refined floor among the best few basins is the best; another basin whose
    // floor lies within chi2 of it makes the scan ambiguous.
    constexpr std::size_t kBasins = 4;
    std::vector<std::pair<double, double>> floors;  // (cost, shift)
    for (std::size_t m = 0; m < std::min(kBasins, minima.size()); ++m) {
        double at = 0.0;
        const double v = refine(minima[m], &at);
        floors.emplace_back(v, at);
    }
    const auto best = std::min_element(floors.begin(), floors.end());
    for (const auto& f : floors) {
        const bool apart = std::abs(f.second - best->second) > c.plane_radius_m;
        if (apart && f.first - best->first < chi2) out.ambiguous = true;
    }
    // Evidence, not just a minimum: far from the best, every candidate must cost chi2 more
    // (else the scan does not say where along u the tower is: a flat or multi-modal profile),
    // and the best must explain kMinPoints points. Measured at 20 km/h under realistic
    // conditions: 15 far points of which 2-4 fit anywhere, a 1.3 m shift "won" by a cost
    // difference of 2, and ICP locked 2.2 m off with sigma 0.07 m (NEES 1578).
    for (int k = -steps; k <= steps; ++k) {
        const bool apart = std::abs(k * step - best->second) > c.plane_radius_m;
        if (apart && cost[std::size_t(k + steps)] - best->first < chi2) out.ambiguous = true;
    }
    Spread spread;
    cost_at(best->second, &out.inliers, &spread);
    // One laser's returns are a line (a ground ring beside a footing, one horizontal member):
    // measured on a sampled 110 kV world, a ground ring 100 m ahead fitted a tower's lowest
    // bracing 18 m along the span and 2.3 m up, at the search's end, with no point fitting at
    // the prediction; the filter jumped there and was lost. A tower answers with several rings.
    if (out.inliers > 0) {
        const double ring = c.ring_spacing_deg * M_PI / 180.0 * spread.range_sum / out.inliers;
        if (spread.z_max - spread.z_min < 0.5 * ring) out.ambiguous = true;
    }
    // A best at the search's end stays a candidate: the truth beyond 3.3 sigma of an
    // overconfident prediction is what it then leads the IEKF to (measured: leaving such scans
    // out delayed tower C by 4 s at 50 km/h, along 1.75 -> 2.57 m max).
    if (out.inliers < kMinPoints) out.ambiguous = true;
    if (std::abs(best->second) > 0.5 * step) out.shift = best->second * u;
    return out;
}

}  // namespace spanbench::localizer
