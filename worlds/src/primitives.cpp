#include "primitives.hpp"

#include <cmath>

namespace spanbench::worlds::detail {
namespace {

// Two unit vectors perpendicular to axis (deterministic choice).
void Basis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
    const Eigen::Vector3d ref =
        std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    u = axis.cross(ref).normalized();
    v = axis.cross(u).normalized();
}

}  // namespace

void AddPrism(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, int sides,
              Label label, int instance) {
    const Eigen::Vector3d axis = (b - a).normalized();
    Eigen::Vector3d u, v;
    Basis(axis, u, v);
    const std::size_t base = mesh.vertices.size();
    for (int i = 0; i < sides; ++i) {
        const double phi = 2.0 * M_PI * (i + 0.5) / sides;
        const Eigen::Vector3d off = r * (std::cos(phi) * u + std::sin(phi) * v);
        mesh.AddVertex(a + off);
        mesh.AddVertex(b + off);
    }
    for (int i = 0; i < sides; ++i) {
        const std::size_t j = (i + 1) % sides;
        const std::size_t a0 = base + 2 * i, b0 = a0 + 1, a1 = base + 2 * j, b1 = a1 + 1;
        mesh.AddTriangle(a0, a1, b1, label, instance);
        mesh.AddTriangle(a0, b1, b0, label, instance);
    }
    for (int i = 1; i + 1 < sides; ++i) {  // caps as fans
        mesh.AddTriangle(base, base + 2 * (i + 1), base + 2 * i, label, instance);
        mesh.AddTriangle(base + 1, base + 2 * i + 1, base + 2 * (i + 1) + 1, label, instance);
    }
}

void AddCone(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, int sides,
             Label label, int instance) {
    const Eigen::Vector3d axis = (b - a).normalized();
    Eigen::Vector3d u, v;
    Basis(axis, u, v);
    const std::size_t apex = mesh.AddVertex(b);
    const std::size_t centre = mesh.AddVertex(a);
    const std::size_t ring = mesh.vertices.size();
    for (int i = 0; i < sides; ++i) {
        const double phi = 2.0 * M_PI * i / sides;
        mesh.AddVertex(a + r * (std::cos(phi) * u + std::sin(phi) * v));
    }
    for (int i = 0; i < sides; ++i) {
        const std::size_t p = ring + i, q = ring + (i + 1) % sides;
        mesh.AddTriangle(p, q, apex, label, instance);
        mesh.AddTriangle(centre, q, p, label, instance);
    }
}

}  // namespace spanbench::worlds::detail
