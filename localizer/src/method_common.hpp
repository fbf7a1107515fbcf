// Internal pieces every method shares: scan preparation (deskew, crop, downsample) and timing.
#pragma once

#include <chrono>
#include <vector>

#include "spanbench/localizer/cloud.hpp"
#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {

/// Deskews (when enabled) with the motion model's prediction over the revolution, then crops
/// and downsamples. Points stay in the lidar frame at the scan start.
std::vector<Eigen::Vector3f> PrepareScan(const LidarFrame& frame, const MotionModel& motion,
                                         const ScanConfig& config);

/// The prior map's own error added to a reported pose covariance's position block (translation
/// first, map frame): what an estimate relative to the map cannot know of the map's offset.
void AddMapError(const MapErrorConfig& map_error, Eigen::Matrix<double, 6, 6>* covariance);

/// A filter's pose covariance and information reported for the lidar pose: `J` maps the
/// filter's (dp, dtheta) error to the lidar pose's (map frame), `pose_covariance` is that
/// error's covariance and `information` the update's over it. Sets the covariance (with the
/// map's own error, AddMapError) and the information's weakest direction.
void ReportPoseCovariance(const Eigen::Matrix<double, 6, 6>& J,
                          const Eigen::Matrix<double, 6, 6>& pose_covariance,
                          const Eigen::Matrix<double, 6, 6>& information,
                          const MapErrorConfig& map_error, FrameResult* out);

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
