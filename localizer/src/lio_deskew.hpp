// lio's deskew: FAST-LIO2's back-propagation (Xu et al. 2022, Sec. IV-B; IMU_Processing's
// UndistortPcl). The filter is propagated forward over the sweep, keeping its nominal state
// and held readings at every IMU sample; each point is then moved into the IMU frame at the
// sweep's end, from the pose at its own time integrated from the sample before it.
#pragma once

#include <vector>

#include "eskf.hpp"

namespace spanbench::localizer {

/// The nominal state at an IMU sample and what is held until the next one: the angular rate
/// less the gyro bias (IMU frame) and the acceleration in the map frame, gravity included.
struct SweepPose {
    double t = 0.0;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    Eigen::Vector3d w = Eigen::Vector3d::Zero();      ///< [rad/s] held over [t, next t)
    Eigen::Vector3d a_map = Eigen::Vector3d::Zero();  ///< [m/s^2] held over [t, next t)
};

/// The sweep pose at x with the reading held from there (IntegrateNominal's kinematics).
SweepPose SweepPoseOf(const NominalState& x, const Eigen::Vector3d& gyro,
                      const Eigen::Vector3d& accel, const Eigen::Vector3d& gravity, double t);

/// Poses of a sweep (ascending times), the last at the sweep's end: moves IMU-frame points taken
/// at their own times into the IMU frame at the end.
class SweepDeskew {
  public:
    explicit SweepDeskew(std::vector<SweepPose> poses);

    /// The IMU pose at time t (R, p), integrated from the last pose at or before t (the first
    /// before the sweep's start).
    void PoseAt(double t, Eigen::Matrix3d* R, Eigen::Vector3d* p) const;
    /// A point measured in the IMU frame at time t, in the IMU frame at the sweep's end.
    Eigen::Vector3d ToEnd(double t, const Eigen::Vector3d& p_imu) const;

    const SweepPose& end() const { return poses_.back(); }
    const std::vector<SweepPose>& poses() const { return poses_; }

  private:
    std::vector<SweepPose> poses_;
};

}  // namespace spanbench::localizer
