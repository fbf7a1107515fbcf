// One conductor of a bundle out of the scan points near a map wire.
#include "secant_conductor.hpp"

#include <algorithm>
#include <numeric>

namespace spanbench::localizer {
namespace {

int Root(std::vector<int>& parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

// A pose error shifts the offsets of one conductor by a line in y' (an along-span shift on a
// parabola, a pitch or yaw error); sub-conductors differ by a constant. Removes the common
// least-squares line's slope, so that only the constants and the noise remain.
void RemoveTrend(const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector2d>& offset) {
    const int n = static_cast<int>(points.size());
    if (n < 2) return;
    double my = 0.0;
    Eigen::Vector2d mo = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) {
        my += points[i].y();
        mo += offset[i];
    }
    my /= n;
    mo /= n;
    double syy = 0.0;
    Eigen::Vector2d syo = Eigen::Vector2d::Zero();
    for (int i = 0; i < n; ++i) {
        syy += (points[i].y() - my) * (points[i].y() - my);
        syo += (points[i].y() - my) * (offset[i] - mo);
    }
    if (!(syy > 0.0)) return;
    const Eigen::Vector2d slope = syo / syy;
    for (int i = 0; i < n; ++i) offset[i] -= slope * (points[i].y() - my);
}

}  // namespace

std::vector<Eigen::Vector3d> NearestConductor(const WireModel& wire,
                                              const std::vector<Eigen::Vector3d>& points,
                                              double link_m, int min_points) {
    const int n = static_cast<int>(points.size());
    std::vector<Eigen::Vector2d> offset(n);
    for (int i = 0; i < n; ++i) {
        offset[i] = {points[i].x() - wire.Lateral(), points[i].z() - wire.Height(points[i].y())};
    }
    RemoveTrend(points, offset);
    // Single linkage over the offsets, swept in order of the lateral offset.
    std::vector<int> order(n), parent(n);
    std::iota(order.begin(), order.end(), 0);
    std::iota(parent.begin(), parent.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return offset[a].x() < offset[b].x(); });
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n && offset[order[j]].x() - offset[order[i]].x() < link_m; ++j) {
            if ((offset[order[j]] - offset[order[i]]).norm() < link_m) {
                parent[Root(parent, order[j])] = Root(parent, order[i]);
            }
        }
    }
    std::vector<int> count(n, 0);
    std::vector<Eigen::Vector2d> sum(n, Eigen::Vector2d::Zero());
    for (int i = 0; i < n; ++i) {
        const int r = Root(parent, i);
        ++count[r];
        sum[r] += offset[i];
    }
    int best = -1;
    double best_d = 0.0;
    for (int r = 0; r < n; ++r) {
        if (count[r] < min_points) continue;
        const double d = (sum[r] / count[r]).norm();
        if (best < 0 || d < best_d) {
            best = r;
            best_d = d;
        }
    }
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n && best >= 0; ++i) {
        if (Root(parent, i) == best) out.push_back(points[i]);
    }
    return out;
}

}  // namespace spanbench::localizer
