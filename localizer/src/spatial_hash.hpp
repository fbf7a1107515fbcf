// A uniform hash grid for fixed-radius neighbour queries (Eigen only, no PCL).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace spanbench::localizer {

class SpatialHash {
  public:
    SpatialHash(const std::vector<Eigen::Vector3f>& points, double cell_m)
        : points_(points), cell_(cell_m) {
        for (std::size_t i = 0; i < points.size(); ++i) cells_[KeyOf(points[i])].push_back(int(i));
    }

    /// Indices of points within `radius` (<= cell size) of p, including p itself if stored.
    template <class F>
    void ForEachNear(const Eigen::Vector3f& p, double radius, F&& f) const {
        const Eigen::Vector3i c = CellOf(p);
        const float r2 = float(radius * radius);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (int j : it->second) {
                        if ((points_[j] - p).squaredNorm() <= r2) f(j);
                    }
                }
    }

    const std::vector<Eigen::Vector3f>& points() const { return points_; }

  private:
    Eigen::Vector3i CellOf(const Eigen::Vector3f& p) const {
        return Eigen::Vector3i(int(std::floor(p.x() / cell_)), int(std::floor(p.y() / cell_)),
                               int(std::floor(p.z() / cell_)));
    }
    static std::uint64_t Key(const Eigen::Vector3i& c) {
        const auto u = [](int v) { return std::uint64_t(std::int64_t(v) + (1 << 20)) & 0x1FFFFF; };
        return u(c.x()) | (u(c.y()) << 21) | (u(c.z()) << 42);
    }
    std::uint64_t KeyOf(const Eigen::Vector3f& p) const { return Key(CellOf(p)); }

    std::vector<Eigen::Vector3f> points_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace spanbench::localizer
