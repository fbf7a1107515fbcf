// Association of a scan's wire points to one map wire, conductor by conductor: the
// sub-conductors of a bundle are separate lines, and a map wire is one of them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

/// `points` are in `wire`'s plane coordinates (x', y', z). Groups them by their offset from the
/// curve, (x' - L, z - f(y')) less its common linear trend in y', linking offsets closer than
/// `link_m` (single linkage), and returns the group of at least `min_points` whose mean offset is
/// nearest the curve; empty when there is none.
std::vector<Eigen::Vector3d> NearestConductor(const WireModel& wire,
                                              const std::vector<Eigen::Vector3d>& points,
                                              double link_m, int min_points);

}  // namespace spanbench::localizer
