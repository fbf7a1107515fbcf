// A known scene built in code: one box "tower" 4 × 4 × 30 m on the origin, a ground quad, and
// one wire leaving the tower top towards +y.
#pragma once

#include <Eigen/Core>

#include "spanbench/render/camera.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::render::testing {

inline void AddBox(worlds::Mesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   worlds::Label label) {
    std::size_t v[8];
    for (int i = 0; i < 8; ++i) {
        v[i] = m.AddVertex(Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                           i & 4 ? hi.z() : lo.z()));
    }
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces) {
        m.AddTriangle(v[f[0]], v[f[1]], v[f[2]], label, 0);
        m.AddTriangle(v[f[0]], v[f[2]], v[f[3]], label, 0);
    }
}

inline worlds::World OneTowerWorld() {
    worlds::World w;
    worlds::Tower t;
    t.id = 0;
    t.base = Eigen::Vector3d::Zero();
    t.height_m = 30.0;
    w.towers.push_back(t);
    AddBox(w.mesh, {-2, -2, 0}, {2, 2, 30}, worlds::Label::kTower);
    // Ground: a thin slab well below the camera.
    AddBox(w.mesh, {-300, -300, -1}, {300, 300, 0}, worlds::Label::kTerrain);
    worlds::Wire wire;
    wire.id = 0;
    wire.label = worlds::Label::kConductor;
    wire.curve = worlds::Catenary({0, 2, 28}, {0, 150, 28}, 800.0);
    w.wires.push_back(wire);
    return w;
}

/// Level with the tower's middle, 60 m to its west, looking east.
inline Camera FacingTowerCamera() {
    Camera c;
    c.eye = {-60, 0, 15};
    c.target = {0, 0, 15};
    c.fov_y_deg = 50;
    return c;
}

}  // namespace spanbench::render::testing
