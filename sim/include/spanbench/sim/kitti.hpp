// Flights as KITTI odometry folders (the devkit's layout), for KITTI-style pipelines.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "spanbench/sim/recording.hpp"

namespace spanbench::sim {

/// KITTI's camera 0 axes from the Velodyne's (x right, y down, z forward from x forward, y
/// left, z up): the rotation of calib.txt's Tr (no lever arm; spanbench has no camera).
Eigen::Isometry3d KittiTrVeloToCam();

/// Writes `out_dir` (staged, then renamed): velodyne/%06d.bin (float32 x y z reflectance, the
/// sensor frame, reflectance = intensity / 100 in [0, 1]), poses.txt (per scan, 12 numbers:
/// the 3x4 row-major camera-0 pose in the first scan's camera-0 frame,
/// Tr·T_lidar0⁻¹·T_lidarK·Tr⁻¹), times.txt (s after the first scan) and calib.txt (P0-P3 = [I|0],
/// no camera; Tr). Throws io::DataError (an existing non-KITTI directory) or io::WriteError.
void ExportKitti(const FlightReader& flight, const std::string& out_dir);

}  // namespace spanbench::sim
