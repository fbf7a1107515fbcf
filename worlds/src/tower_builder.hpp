// Lattice towers: geometry of the steel body, cross-arms, peaks and insulator strings, and the
// attachment points the conductors hang from (file-local to worlds/).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/worlds/world.hpp"

namespace spanbench::worlds::detail {

/// A phase position in the tower frame (x along the line, y left, z up from the base).
struct PhaseSlot {
    double y = 0.0;
    double z_arm = 0.0;  ///< height of the cross-arm the string hangs from
};

/// Phase slots for the recipe's layout on a tower of peak height `height_m`.
std::vector<PhaseSlot> PhaseSlots(const WorldRecipe& recipe, double height_m);
/// Shield-wire peak tips in the tower frame.
std::vector<Eigen::Vector3d> PeakTips(const WorldRecipe& recipe, double height_m);

/// Offsets of the sub-conductors of a bundle in the plane across the conductor (u = horizontal
/// across, v = up).
std::vector<Eigen::Vector2d> BundleOffsets(int bundle, double spacing_m);

/// Fills tower.attachments and appends the tower's triangles (world frame) to `mesh`.
/// dir_back / dir_fwd: unit horizontal directions to the previous / next tower (zero if none).
void BuildTower(const WorldRecipe& recipe, const Eigen::Vector2d& dir_back,
                const Eigen::Vector2d& dir_fwd, Tower& tower, Mesh& mesh);

}  // namespace spanbench::worlds::detail
