// Point-cloud helpers shared by the methods (src/cloud.cpp): deskewing, voxel downsampling,
// range cropping.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

/// Deskewed points in the frame at the scan start: point at offset tau is moved by the motion
/// T_start_end interpolated (slerp/lerp) at tau / duration.
std::vector<Eigen::Vector3f> Deskew(const LidarFrame& frame, const Eigen::Isometry3d& T_start_end,
                                    double duration_s);
/// Points as given (no deskewing).
std::vector<Eigen::Vector3f> Positions(const LidarFrame& frame);
/// The largest point time offset (the revolution's duration) [s].
double FrameDuration(const LidarFrame& frame);

/// One point per occupied voxel (the first in input order), deterministic.
std::vector<Eigen::Vector3f> VoxelDownsample(const std::vector<Eigen::Vector3f>& points,
                                             double voxel_m);
/// Points with min_m <= |p| <= max_m.
std::vector<Eigen::Vector3f> CropRange(const std::vector<Eigen::Vector3f>& points, double min_m,
                                       double max_m);

}  // namespace spanbench::localizer
