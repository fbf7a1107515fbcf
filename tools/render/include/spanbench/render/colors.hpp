// Colours: one palette for surfaces, a distinct one for scan points, a perceptual colour map for
// scalars, and Lambert shading done on the CPU so every backend gives the same pixels.
#pragma once

#include <Eigen/Core>

#include "spanbench/render/scene.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::render {

/// Surface colour of a mesh face or wire of this class (muted: the scene's background).
Rgb SurfaceColor(worlds::Label label);
/// Colour of a scan point of this class (saturated, colour-blind safe: Okabe–Ito).
Rgb PointColor(worlds::Label label);
/// Perceptual colour map (viridis) at t in [0, 1] (clamped).
Rgb ScalarColor(double t);
/// Distinct colour per laser ring.
Rgb RingColor(int ring);
/// Colour of trajectory `index`: 0 = ground truth (black), then one per estimate.
Rgb TrajectoryColor(int index);

struct Lighting {
    Eigen::Vector3d to_light = Eigen::Vector3d(-0.45, 0.55, 0.70).normalized();  ///< from NW, high
    double ambient = 0.40;  ///< fraction of the colour lit by the sky alone
};
/// color · (ambient + (1 − ambient)·|n·l|): two-sided, since lattice faces have either winding.
Rgb Shade(const Rgb& color, const Eigen::Vector3d& normal, const Lighting& lighting);

}  // namespace spanbench::render
