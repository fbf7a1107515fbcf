#include "spanbench/render/views.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace spanbench::render {

namespace {

struct Box {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    void Add(const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
    bool empty() const { return !(lo.x() <= hi.x()); }
};

// Coordinates along (u, v, z) of a world point, u and v horizontal unit vectors.
Eigen::Vector3d InFrame(const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                        const Eigen::Vector3d& v) {
    return {p.dot(u), p.dot(v), p.z()};
}

void AddWire(const worlds::Wire& w, const Eigen::Vector3d& u, const Eigen::Vector3d& v, Box& box) {
    const double l = w.curve.length();
    for (int i = 0; i <= 16; ++i) box.Add(InFrame(w.curve.Point(l * i / 16.0), u, v));
}

void AddTower(const worlds::Tower& t, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
              Box& box) {
    box.Add(InFrame(t.base, u, v));
    box.Add(InFrame(t.base + Eigen::Vector3d(0, 0, t.height_m), u, v));
    for (const auto& a : t.attachments) box.Add(InFrame(a.string_top, u, v));
}

Eigen::Vector3d Axis(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    Eigen::Vector3d d(to.x() - from.x(), to.y() - from.y(), 0.0);
    return d.norm() > 1e-9 ? d.normalized() : Eigen::Vector3d::UnitX();
}

}  // namespace

Camera ChaseCamera(const Eigen::Vector3d& position, const Eigen::Vector3d& heading,
                   const ChaseOptions& options) {
    Eigen::Vector3d f(heading.x(), heading.y(), 0.0);
    f = f.norm() > 1e-9 ? f.normalized() : Eigen::Vector3d::UnitX();
    Camera c;
    c.eye = position - options.back_m * f + options.up_m * Eigen::Vector3d::UnitZ();
    c.target = position + options.ahead_m * f;
    c.fov_y_deg = options.fov_y_deg;
    c.near_m = 0.5;
    c.far_m = 6000.0;
    return c;
}

Camera TopCamera(const worlds::World& world, const std::vector<Eigen::Vector3d>& extra,
                 double aspect, double margin) {
    // The corridor axis snapped to the nearest of E, N, W, S: the terrain grid stays aligned
    // with the image edges and the corridor runs across the wide side.
    Eigen::Vector3d u = Eigen::Vector3d::UnitX();
    if (world.towers.size() >= 2) {
        const Eigen::Vector3d axis = Axis(world.towers.front().base, world.towers.back().base);
        const double quarter = std::round(std::atan2(axis.y(), axis.x()) / (0.5 * M_PI));
        u = Eigen::Vector3d(std::cos(quarter * 0.5 * M_PI), std::sin(quarter * 0.5 * M_PI), 0.0);
    }
    const Eigen::Vector3d v = Eigen::Vector3d::UnitZ().cross(u);  // left of the axis
    Box box;
    for (const auto& t : world.towers) AddTower(t, u, v, box);
    for (const auto& w : world.wires) AddWire(w, u, v, box);
    for (const auto& p : extra) box.Add(InFrame(p, u, v));
    if (box.empty()) box.Add(Eigen::Vector3d::Zero());
    const Eigen::Vector3d size = (box.hi - box.lo).cwiseMax(10.0);
    const Eigen::Vector3d mid = 0.5 * (box.lo + box.hi);
    const Eigen::Vector3d centre = mid.x() * u + mid.y() * v;
    Camera c;
    c.orthographic = true;
    c.ortho_height_m = std::max(size.y(), size.x() / aspect) * (1.0 + 2.0 * margin);
    const double height = box.hi.z() + 500.0;
    c.eye = centre + Eigen::Vector3d(0, 0, height);
    c.target = centre + Eigen::Vector3d(0, 0, box.lo.z());
    c.up = v;  // image right = u: the corridor runs left to right
    c.near_m = 1.0;
    c.far_m = height - box.lo.z() + 500.0;
    return c;
}

Camera SideCamera(const worlds::World& world, int span, double aspect, double clip_m,
                  double margin) {
    if (span < 0 || span + 1 >= static_cast<int>(world.towers.size())) {
        throw std::out_of_range("span " + std::to_string(span) + " does not exist (the world has " +
                                std::to_string(std::max<int>(0, world.towers.size() - 1)) +
                                " spans)");
    }
    const worlds::Tower& a = world.towers[span];
    const worlds::Tower& b = world.towers[span + 1];
    const Eigen::Vector3d u = Axis(a.base, b.base);
    const Eigen::Vector3d v = Eigen::Vector3d::UnitZ().cross(u);
    Box box;
    AddTower(a, u, v, box);
    AddTower(b, u, v, box);
    for (const auto& w : world.wires) {
        if (w.span == span) AddWire(w, u, v, box);
    }
    const Eigen::Vector3d size = (box.hi - box.lo).cwiseMax(10.0);
    const Eigen::Vector3d mid = 0.5 * (box.lo + box.hi);
    const double distance = 2000.0;
    Camera c;
    c.orthographic = true;
    c.ortho_height_m = std::max(size.z(), size.x() / aspect) * (1.0 + 2.0 * margin);
    // Ground line a fifth of the way up when everything still fits, else centred.
    double z = mid.z();
    if (size.z() < 0.65 * c.ortho_height_m) z = box.lo.z() + 0.32 * c.ortho_height_m;
    const Eigen::Vector3d centre = mid.x() * u + mid.y() * v + z * Eigen::Vector3d::UnitZ();
    c.eye = centre - distance * v;  // on the right of the line, looking left: u points right
    c.target = centre;
    c.up = Eigen::Vector3d::UnitZ();
    c.near_m = distance - 0.5 * size.y() - clip_m;
    c.far_m = distance + 3000.0;
    return c;
}

int TerrainStride(const Camera& camera, int height_px, double cell_m, double max_cell_px) {
    if (!camera.orthographic || cell_m <= 0.0 || height_px <= 0) return 1;
    const double cell_px = cell_m * height_px / camera.ortho_height_m;
    return std::clamp(static_cast<int>(max_cell_px / cell_px), 1, 8);
}

}  // namespace spanbench::render
