#include "spanbench/render/camera.hpp"

#include <cmath>

namespace spanbench::render {

Eigen::Matrix4d ViewMatrix(const Camera& camera) {
    const Eigen::Vector3d f = (camera.target - camera.eye).normalized();
    Eigen::Vector3d s = f.cross(camera.up);
    if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());  // looking along `up`
    s.normalize();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(camera.eye);
    m(1, 3) = -u.dot(camera.eye);
    m(2, 3) = f.dot(camera.eye);
    return m;
}

Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect) {
    const double n = camera.near_m, f = camera.far_m;
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    if (camera.orthographic) {
        const double top = 0.5 * camera.ortho_height_m, right = top * aspect;
        p(0, 0) = 1.0 / right;
        p(1, 1) = 1.0 / top;
        p(2, 2) = -2.0 / (f - n);
        p(2, 3) = -(f + n) / (f - n);
        p(3, 3) = 1.0;
    } else {
        const double t = 1.0 / std::tan(0.5 * camera.fov_y_deg * M_PI / 180.0);
        p(0, 0) = t / aspect;
        p(1, 1) = t;
        p(2, 2) = -(f + n) / (f - n);
        p(2, 3) = -2.0 * f * n / (f - n);
        p(3, 2) = -1.0;
    }
    return p;
}

Projection Project(const Camera& camera, int width_px, int height_px, const Eigen::Vector3d& p) {
    const double aspect = static_cast<double>(width_px) / height_px;
    const Eigen::Vector4d clip =
        ProjectionMatrix(camera, aspect) * ViewMatrix(camera) * p.homogeneous();
    Projection out;
    if (clip.w() <= 0.0) return out;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    out.pixel =
        Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width_px, 0.5 * (1.0 - ndc.y()) * height_px);
    out.depth = 0.5 * (ndc.z() + 1.0);
    out.visible = std::abs(ndc.x()) <= 1.0 && std::abs(ndc.y()) <= 1.0 && std::abs(ndc.z()) <= 1.0;
    return out;
}

}  // namespace spanbench::render
