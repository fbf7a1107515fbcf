// A scan placed in the world for pictures: points (sim::ScanInWorld), the sensor-frame points
// at the scan start, labels, intensity and ring (the render library knows nothing of sim).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

struct WorldScan {
    double t_start = 0.0;
    Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();  ///< at t_start
    std::vector<Eigen::Vector3d> points;                              ///< world frame, de-skewed
    std::vector<Eigen::Vector3d> points_lidar;  ///< sensor frame at t_start, de-skewed
    std::vector<worlds::Label> labels;
    std::vector<float> intensity;
    std::vector<int> ring;
};

/// `frame` of the flight `record` with the ground truth at every point's time.
WorldScan MakeWorldScan(const sim::RecordedFrame& frame, const sim::FlightRecord& record);

/// "out/est/estimate_secant.tum" → "secant"; other names → the file's stem.
std::string MethodName(const std::string& tum_path);

}  // namespace spanbench::loop
