// Hand-made worlds for the sim tests: walls, boxes and single wires built in code.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim::test {

/// Quad a-b-c-d (two triangles) with one label.
inline void AddQuad(worlds::World& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                    worlds::Label label = worlds::Label::kTower) {
    const std::size_t ia = w.mesh.AddVertex(a), ib = w.mesh.AddVertex(b);
    const std::size_t ic = w.mesh.AddVertex(c), id = w.mesh.AddVertex(d);
    w.mesh.AddTriangle(ia, ib, ic, label, -1);
    w.mesh.AddTriangle(ia, ic, id, label, -1);
}

/// Wall x = x0 spanning |y|, |z| ≤ half.
inline void AddWallX(worlds::World& w, double x0, double half = 200.0,
                     worlds::Label label = worlds::Label::kTower) {
    AddQuad(w, {x0, -half, -half}, {x0, half, -half}, {x0, half, half}, {x0, -half, half}, label);
}

/// Closed axis-aligned cube of side 2·half centred on the origin.
inline void AddBox(worlds::World& w, double h) {
    AddWallX(w, h, h);
    AddWallX(w, -h, h);
    AddQuad(w, {-h, h, -h}, {h, h, -h}, {h, h, h}, {-h, h, h});
    AddQuad(w, {-h, -h, -h}, {h, -h, -h}, {h, -h, h}, {-h, -h, h});
    AddQuad(w, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h});
    AddQuad(w, {-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, worlds::Label::kTerrain);
}

/// A conductor between p0 and p1 with catenary parameter a.
inline int AddWire(worlds::World& w, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double a,
                   double diameter_m) {
    worlds::Wire wire;
    wire.id = static_cast<int>(w.wires.size());
    wire.diameter_m = diameter_m;
    wire.label = worlds::Label::kConductor;
    wire.curve = worlds::Catenary(p0, p1, a);
    w.wires.push_back(wire);
    return wire.id;
}

/// Lidar config with the spin axis along world y (roll 90°): every ring crosses a wire that
/// runs along y, as an upright sensor's rings cross a vertical pole.
inline LidarConfig SidewaysLidar(LidarConfig c = {}) {
    c.T_body_lidar.linear() =
        Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return c;
}

}  // namespace spanbench::sim::test
