// A pinhole or orthographic camera looking from `eye` at `target`, and the matrices the renderer
// loads. Pixel coordinates: x right, y down, origin at the top-left corner of the image.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spanbench::render {

struct Camera {
    Eigen::Vector3d eye = Eigen::Vector3d(-50.0, 0.0, 30.0);
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< need not be orthogonal to the view axis
    bool orthographic = false;
    double fov_y_deg = 55.0;        ///< perspective: vertical field of view
    double ortho_height_m = 100.0;  ///< orthographic: world height the image spans
    double near_m = 0.5;
    double far_m = 5000.0;
};

/// World → camera (OpenGL convention: camera looks down −z, y up).
Eigen::Matrix4d ViewMatrix(const Camera& camera);
/// Camera → clip space for an image of the given aspect (width / height).
Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect);

struct Projection {
    bool visible = false;  ///< inside the view volume (in front, between near and far)
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
    double depth = 0.0;  ///< window depth in [0, 1]
};
/// Where a world point lands in a width × height image.
Projection Project(const Camera& camera, int width_px, int height_px, const Eigen::Vector3d& p);

}  // namespace spanbench::render
