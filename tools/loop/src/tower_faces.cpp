#include "tower_faces.hpp"

#include <cmath>

namespace spanbench::loop {

std::int64_t TowerFaces::Key(int x, int y, int z) {
    return (static_cast<std::int64_t>(x) * 73856093) ^ (static_cast<std::int64_t>(y) * 19349663) ^
           (static_cast<std::int64_t>(z) * 83492791);
}

TowerFaces::TowerFaces(const worlds::Mesh& m, bool vegetation) : mesh_(m) {
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
        const bool tower =
            m.labels[f] == worlds::Label::kTower || m.labels[f] == worlds::Label::kInsulator;
        if (vegetation ? m.labels[f] != worlds::Label::kVegetation : !tower) continue;
        Eigen::Vector3f lo = m.vertices[m.triangles[f][0]], hi = lo;
        for (int k = 1; k < 3; ++k) {
            lo = lo.cwiseMin(m.vertices[m.triangles[f][k]]);
            hi = hi.cwiseMax(m.vertices[m.triangles[f][k]]);
        }
        const Eigen::Vector3i a = (lo.cast<double>() / cell_).array().floor().cast<int>();
        const Eigen::Vector3i b = (hi.cast<double>() / cell_).array().floor().cast<int>();
        for (int x = a.x(); x <= b.x(); ++x)
            for (int y = a.y(); y <= b.y(); ++y)
                for (int z = a.z(); z <= b.z(); ++z)
                    cells_[Key(x, y, z)].push_back(static_cast<int>(f));
    }
}

int TowerFaces::Nearest(const Eigen::Vector3d& w, double max_d, Eigen::Vector3d* n,
                        Eigen::Vector3d* on_face) const {
    const auto it = cells_.find(Key(int(std::floor(w.x() / cell_)), int(std::floor(w.y() / cell_)),
                                    int(std::floor(w.z() / cell_))));
    if (it == cells_.end()) return -1;
    double best = max_d;
    int found = -1;
    for (int f : it->second) {
        const Eigen::Vector3d a = mesh_.vertices[mesh_.triangles[f][0]].cast<double>();
        const Eigen::Vector3d b = mesh_.vertices[mesh_.triangles[f][1]].cast<double>();
        const Eigen::Vector3d c = mesh_.vertices[mesh_.triangles[f][2]].cast<double>();
        Eigen::Vector3d normal = (b - a).cross(c - a);
        if (normal.norm() < 1e-12) continue;
        normal.normalize();
        const double d = std::abs(normal.dot(w - a));
        const Eigen::Vector3d q = w - normal.dot(w - a) * normal;
        const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c).array() - 0.05;
        const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c).array() + 0.05;
        if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any()) continue;
        if (d < best) {
            best = d, *n = normal, found = mesh_.instances[f];
            if (on_face) *on_face = a;
        }
    }
    return found;
}

}  // namespace spanbench::loop
