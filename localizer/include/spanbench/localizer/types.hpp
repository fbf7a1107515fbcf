// The localizer's input and output types: LiDAR frames, IMU samples, per-frame results.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace spanbench::localizer {

/// One raw return in the sensor frame (x forward, y left, z up).
struct LidarPoint {
    Eigen::Vector3f p = Eigen::Vector3f::Zero();  ///< [m]
    float intensity = 0.0f;
    std::uint16_t ring = 0;
    float time_s = 0.0f;  ///< offset from the frame's start time [s]
};

/// One revolution as the driver gives it: raw, motion-distorted.
struct LidarFrame {
    double t_start = 0.0;  ///< [s]
    std::vector<LidarPoint> points;
};

/// One IMU sample in the IMU frame.
struct ImuSample {
    double t = 0.0;                                   ///< [s]
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< angular rate [rad/s]
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< specific force [m/s^2] (+g up at rest)
};

enum class Status { kOk, kDegraded, kLost };
const char* StatusName(Status status);

struct FrameResult {
    Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();  ///< at the frame's start
    Status status = Status::kLost;
    double score = 0.0;  ///< method-specific match quality, larger is better
    int iterations = 0;
    double wall_ms = 0.0;
    /// Covariance of T_map_lidar's error, translation [m] first, then rotation [rad] (map-frame
    /// perturbation: R_true = Exp(dtheta) R). Zero when has_covariance is false.
    bool has_covariance = false;
    Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
    /// The update's information matrix (same order): its smallest eigenvalue and unit
    /// eigenvector, the least constrained direction (Zhang, Kaess & Singh 2016). Zero without.
    Eigen::Matrix<double, 6, 1> weakest_direction = Eigen::Matrix<double, 6, 1>::Zero();
    double weakest_eigenvalue = 0.0;
};

/// What every method is started with: the paper assumes the start pose is known.
struct LocalizerInit {
    Eigen::Isometry3d T_map_lidar0 = Eigen::Isometry3d::Identity();
    double t0 = 0.0;                                   ///< [s]
    Eigen::Vector3d v_map0 = Eigen::Vector3d::Zero();  ///< start velocity [m/s], for deskewing
    Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();  ///< extrinsic
    // A start hold is not given: the IMU-aided predictions find it in the IMU data when the
    // start velocity is zero (motion.hpp), align the IMU over it and hold the velocity at zero.
};

}  // namespace spanbench::localizer
