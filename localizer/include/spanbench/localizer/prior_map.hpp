// The prior map of Sec. III: parametric wires (Sec. III-B) stored apart from a voxelized
// tower/terrain cloud. On disk: map_io.hpp.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spanbench::localizer {

/// One reconstructed wire, Eq. (1)-(7). In the wire's vertical plane (world rotated about z by
/// `yaw`, Eq. (1)-(2)) the wire is z = f(y'), f a polynomial; `coefficients` are in the
/// normalized abscissa u = (2 y' - y'_A - y'_B) / (y'_B - y'_A), u in [-1, 1].
struct WireModel {
    std::vector<double> coefficients;  ///< alpha_0..alpha_n of Eq. (3), phi_k(u) = u^k
    Eigen::Vector3f end_a = Eigen::Vector3f::Zero();  ///< wire end points (X, Y, Z) [m]
    Eigen::Vector3f end_b = Eigen::Vector3f::Zero();
    Eigen::Vector2f curve_a = Eigen::Vector2f::Zero();  ///< curve end points (y', z) [m]
    Eigen::Vector2f curve_b = Eigen::Vector2f::Zero();
    double fit_error_m = 0.0;  ///< RMS deviation S of the final fit, Eq. (4)

    int degree() const { return static_cast<int>(coefficients.size()) - 1; }
    /// Eq. (1) with a sign: the angle from the y axis to the end points' XY direction.
    double yaw() const;
    /// The paper's storage: 8 B per coefficient + 2 x 12 B end points + 2 x 8 B curve end
    /// points, 64-120 B for 3-10 coefficients. The yaw is derived from the end points.
    int bytes() const { return 8 * static_cast<int>(coefficients.size()) + 24 + 16; }

    /// Height of the curve at rotated abscissa y' [m].
    double Height(double y_rot) const;
    /// Lateral coordinate x' of the wire's vertical plane [m].
    double Lateral() const;
    /// World point at rotated abscissa y'.
    Eigen::Vector3d PointAt(double y_rot) const;
    /// World points along the curve between the curve end points, `spacing_m` apart.
    std::vector<Eigen::Vector3d> Sample(double spacing_m) const;
};

/// Rotation of Eq. (2) about z: world (x, y) -> wire-plane (x', y').
Eigen::Vector2d RotateToWirePlane(double yaw, const Eigen::Vector2d& xy);
Eigen::Vector2d RotateFromWirePlane(double yaw, const Eigen::Vector2d& xy_rot);

/// What the map's clouds hold besides the wires: `paper` = tower points only (Sec. III: the
/// tower cloud without ground, trees and residue), `full` = every mapping point, the raw wire
/// points kept apart in `wire_points` (the cloud a point-cloud user registers to).
enum class MapContent { kPaper, kFull };
const char* MapContentName(MapContent content);
/// "paper" or "full"; false for anything else.
bool ParseMapContent(const std::string& name, MapContent* content);

/// Axis-aligned box around one tower's points, world [m].
struct TowerBox {
    Eigen::Vector3f min = Eigen::Vector3f::Zero();
    Eigen::Vector3f max = Eigen::Vector3f::Zero();
};

struct PriorMap {
    std::vector<WireModel> wires;
    /// The non-wire cloud (see `content`), voxelized, world [m]: never a mapped wire's point,
    /// so tower planes and per-tower map errors see steel, not conductors.
    std::vector<Eigen::Vector3f> towers;
    /// The raw points of the mapped wires, voxelized, world [m]; `full` only (empty on `paper`).
    std::vector<Eigen::Vector3f> wire_points;
    double voxel_m = 0.0;  ///< voxel size used for `towers` and `wire_points`
    MapContent content = MapContent::kFull;
    std::vector<TowerBox> tower_boxes;  ///< one per tower that carries a mapped wire

    /// The cloud scan-to-map registration (NDT, GICP) aligns to, every wire once: `towers` plus
    /// the raw wire points when the map holds them (`full`: every mapping point), else plus the
    /// wire curves sampled every `wire_spacing_m` (`paper`).
    std::vector<Eigen::Vector3f> Cloud(double wire_spacing_m) const;
};

}  // namespace spanbench::localizer
