// lio's map cloud: voxel hash k-nearest search and the plane test.
#include "lio_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "spanbench/localizer/cloud.hpp"

namespace spanbench::localizer {
namespace {

int CellIndex(float v, double cell) { return int(std::floor(double(v) / cell)); }

}  // namespace

KnnHash::KnnHash(std::vector<Eigen::Vector3f> points, double cell_m) : cell_(cell_m) {
    std::vector<std::uint64_t> keys(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3f& p = points[i];
        keys[i] = Key(CellIndex(p.x(), cell_), CellIndex(p.y(), cell_), CellIndex(p.z(), cell_));
    }
    std::vector<std::uint32_t> order(points.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    points_.reserve(points.size());
    cells_.reserve(points.size() / 2 + 1);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint64_t key = keys[order[k]];
        auto [it, fresh] = cells_.try_emplace(key, std::uint32_t(k), std::uint32_t(k));
        it->second.second = std::uint32_t(k + 1);
        points_.push_back(points[order[k]]);
    }
}

std::uint64_t KnnHash::Key(int x, int y, int z) const {
    const auto u = [](int v) { return std::uint64_t(std::int64_t(v) + (1 << 20)) & 0x1FFFFF; };
    return u(x) | (u(y) << 21) | (u(z) << 42);
}

int KnnHash::Nearest(const Eigen::Vector3f& q, int k, double max_distance_m, std::vector<int>* idx,
                     std::vector<float>* d2) const {
    idx->clear();
    d2->clear();
    if (k <= 0 || points_.empty()) return 0;
    const float max2 = float(max_distance_m * max_distance_m);
    const int cx = CellIndex(q.x(), cell_), cy = CellIndex(q.y(), cell_),
              cz = CellIndex(q.z(), cell_);
    // The query's distance to its own cell's faces: ring r has then covered every point
    // closer than r cells plus that.
    double face = 1e300;
    const int c[3] = {cx, cy, cz};
    for (int a = 0; a < 3; ++a) {
        const double lo = double(q[a]) - c[a] * cell_;
        face = std::min({face, lo, cell_ - lo});
    }
    const auto visit = [&](int x, int y, int z) {
        const auto it = cells_.find(Key(x, y, z));
        if (it == cells_.end()) return;
        for (std::uint32_t j = it->second.first; j < it->second.second; ++j) {
            const float dd = (points_[j] - q).squaredNorm();
            if (dd > max2) continue;
            const int n = int(idx->size());
            if (n == k && !(dd < d2->back() || (dd == d2->back() && int(j) < idx->back()))) {
                continue;
            }
            int at = n == k ? k - 1 : n;
            if (n < k) idx->push_back(0), d2->push_back(0.0f);
            while (at > 0 &&
                   ((*d2)[at - 1] > dd || ((*d2)[at - 1] == dd && (*idx)[at - 1] > int(j)))) {
                (*idx)[at] = (*idx)[at - 1];
                (*d2)[at] = (*d2)[at - 1];
                --at;
            }
            (*idx)[at] = int(j);
            (*d2)[at] = dd;
        }
    };
    for (int r = 0;; ++r) {
        for (int z = cz - r; z <= cz + r; ++z) {
            for (int y = cy - r; y <= cy + r; ++y) {
                const bool edge = std::abs(z - cz) == r || std::abs(y - cy) == r;
                for (int x = cx - r; x <= cx + r; x += edge ? 1 : std::max(1, 2 * r)) {
                    visit(x, y, z);
                }
            }
        }
        const double covered = r * cell_ + face;  // every point closer than this is visited
        if (covered >= max_distance_m) break;
        if (int(idx->size()) == k && double(d2->back()) <= covered * covered) break;
    }
    return int(idx->size());
}

bool FitPlane(const std::vector<Eigen::Vector3d>& points, double tolerance_m,
              const Eigen::Vector3d& query, MapPlane* plane) {
    const std::size_t k = points.size();
    if (k < 3) return false;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points) c += p;
    c /= double(k);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) S += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(S);
    Eigen::Vector3d n = es.eigenvectors().col(0).normalized();  // weakest axis
    const Eigen::Vector3d e = es.eigenvectors().col(2).normalized();
    double off_line = 0.0;
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d r = p - c;
        off_line = std::max(off_line, (r - e * e.dot(r)).norm());
    }
    plane->line = off_line <= tolerance_m;
    if (plane->line) {
        const Eigen::Vector3d r = query - c;
        const Eigen::Vector3d perp = r - e * e.dot(r);
        if (perp.norm() > 1e-6) n = perp.normalized();
    }
    double ss = 0.0;
    for (const Eigen::Vector3d& p : points) {
        const double dist = n.dot(p - c);
        if (std::abs(dist) > tolerance_m) return false;  // FAST-LIO2's test
        ss += dist * dist;
    }
    plane->n = n;
    plane->d = -n.dot(c);
    plane->variance = k > 3 ? ss / double(k - 3) : ss;
    return true;
}

LioMap::LioMap(const PriorMap& map, const LioMatchConfig& config)
    : LioMap(VoxelDownsample(map.Cloud(config.wire_spacing_m), config.map_voxel_m), config) {}

LioMap::LioMap(std::vector<Eigen::Vector3f> cloud, const LioMatchConfig& config)
    : config_(config),
      knn_(std::move(cloud), std::max(0.05, 0.5 * config.max_neighbour_distance_m)) {}

bool LioMap::PlaneAt(const Eigen::Vector3d& p_world, MapPlane* plane) const {
    thread_local std::vector<int> idx;
    thread_local std::vector<float> d2;
    const int k = config_.plane_neighbours;
    if (knn_.Nearest(p_world.cast<float>(), k, config_.max_neighbour_distance_m, &idx, &d2) < k) {
        return false;
    }
    thread_local std::vector<Eigen::Vector3d> near;
    near.clear();
    for (int j : idx) near.push_back(knn_.points()[std::size_t(j)].cast<double>());
    return FitPlane(near, config_.plane_tolerance_m, p_world, plane);
}

}  // namespace spanbench::localizer
