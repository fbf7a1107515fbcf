// Tower positions from the prior map: wire ends above steel.
#include "secant_towers.hpp"

namespace spanbench::localizer {

std::vector<Eigen::Vector2d> TowerWireEnds(const PriorMap& map, double radius_m, double depth_m,
                                           int min_points) {
    std::vector<Eigen::Vector2d> out;
    for (const WireModel& w : map.wires) {
        for (const Eigen::Vector3f& end : {w.end_a, w.end_b}) {
            int below = 0;
            for (const Eigen::Vector3f& p : map.towers) {
                const float depth = end.z() - p.z();
                if (depth >= depth_m && depth <= 2.0 * depth_m &&
                    (p.head<2>() - end.head<2>()).norm() <= radius_m) {
                    ++below;
                }
            }
            if (below >= min_points) out.push_back(end.head<2>().cast<double>());
        }
    }
    return out;
}

}  // namespace spanbench::localizer
