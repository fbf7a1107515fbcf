// Internal pieces every method shares: scan preparation (deskew, crop, downsample) and timing.
#pragma once

#include <chrono>
#include <vector>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {

struct ScanConfig {
    double min_range_m = 1.0;
    double max_range_m = 60.0;
    double voxel_m = 0.4;    ///< downsampling voxel; 0 keeps every point
    int max_points = 20000;  ///< evenly thinned beyond this (biases sub-cell refinement)
    int min_points = 20;     ///< fewer usable points: the frame is lost
};

ScanConfig LoadScanConfig(config::Reader& reader, const ScanConfig& defaults);

/// Deskews (when enabled) with the motion model's prediction over the revolution, then crops
/// and downsamples. Points stay in the lidar frame at the scan start.
std::vector<Eigen::Vector3f> PrepareScan(const LidarFrame& frame, const MotionModel& motion,
                                         const ScanConfig& config);

class Stopwatch {
  public:
    double ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_)
            .count();
    }

  private:
    std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace spanbench::localizer
