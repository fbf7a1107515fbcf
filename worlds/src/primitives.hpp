// Mesh primitives used by the tower, insulator and tree builders (file-local to worlds/).
#pragma once

#include <Eigen/Geometry>

#include "spanbench/worlds/world.hpp"

namespace spanbench::worlds::detail {

/// A prism with `sides` faces and radius r around segment a–b, with caps. `sides` = 4 gives a
/// square beam (lattice members).
void AddPrism(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, int sides,
              Label label, int instance);

/// A cone from a base disc (centre a, radius r) to apex b.
void AddCone(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, int sides,
             Label label, int instance);

}  // namespace spanbench::worlds::detail
