// The three standard views (the paper's Fig. 10–13 kinds): chase camera behind the UAV, top view
// of the corridor, side view of one span.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/render/camera.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::render {

struct ChaseOptions {
    double back_m = 35.0;   ///< eye behind the UAV, along the heading
    double up_m = 14.0;     ///< eye above the UAV
    double ahead_m = 30.0;  ///< look-at point ahead of the UAV
    double fov_y_deg = 60.0;
};
/// Perspective camera behind `position` looking along the horizontal part of `heading`.
Camera ChaseCamera(const Eigen::Vector3d& position, const Eigen::Vector3d& heading,
                   const ChaseOptions& options = {});

/// Orthographic view straight down on the corridor, its axis (first → last tower) horizontal in
/// the image; towers, wires and `extra` points (trajectories) fit with `margin` on each side.
Camera TopCamera(const worlds::World& world, const std::vector<Eigen::Vector3d>& extra,
                 double aspect, double margin = 0.06);

/// Orthographic view across span `span` (tower span → span+1, left to right), keeping only what
/// lies behind a plane `clip_m` in front of the span (so near terrain does not hide it).
/// Throws std::out_of_range for a span the world does not have.
Camera SideCamera(const worlds::World& world, int span, double aspect, double clip_m = 60.0,
                  double margin = 0.08);

/// Heightfield stride for WorldStyle::terrain_stride: in an orthographic view, the largest (up to
/// 8) that keeps drawn cells under `max_cell_px` pixels; 1 in perspective (near cells are large).
int TerrainStride(const Camera& camera, int height_px, double cell_m, double max_cell_px = 8.0);

}  // namespace spanbench::render
