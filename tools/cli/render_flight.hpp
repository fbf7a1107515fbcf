// Flight recordings → plain arrays for the renderer (the render library knows nothing of sim).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "spanbench/common/tum.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::cli {

/// One scan, every point placed in the world with the ground-truth pose at its own firing time.
struct WorldScan {
    double t_start = 0.0;
    Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();  ///< at t_start
    std::vector<Eigen::Vector3d> points;                              ///< world frame, de-skewed
    std::vector<Eigen::Vector3d> points_lidar;  ///< sensor frame at t_start, de-skewed
    std::vector<worlds::Label> labels;
    std::vector<float> intensity;
    std::vector<int> ring;
};

/// Frame `index` of the flight. The dense trajectory gives the motion during the scan:
/// T_world_lidar(t) = T_world_x(t) · T_world_x(t0)⁻¹ · T_world_lidar(t0), whatever rigid frame x
/// the dense trajectory is recorded in.
WorldScan LoadWorldScan(const sim::FlightReader& flight, int index);

/// "out/est/estimate_secant.tum" → "secant"; other names → the file's stem.
std::string MethodName(const std::string& tum_path);

}  // namespace spanbench::cli
