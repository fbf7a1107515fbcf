// Where the prior map's towers are, from the map alone: wire ends with a tower body below.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

/// The horizontal positions of the wire ends (end_a, end_b) that hang from a tower: at least
/// `min_points` of the map's tower cloud lie within `radius_m` horizontally and between
/// `depth_m` and 2 `depth_m` below the end (the tower's body). A wire fitted to a fragment
/// ends mid-span, where below the wire there is air down to the ground clearance.
std::vector<Eigen::Vector2d> TowerWireEnds(const PriorMap& map, double radius_m, double depth_m,
                                           int min_points);

}  // namespace spanbench::localizer
