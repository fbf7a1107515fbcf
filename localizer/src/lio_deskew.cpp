// lio's deskew by back-propagation over the sweep.
#include "lio_deskew.hpp"

#include <algorithm>

namespace spanbench::localizer {

SweepPose SweepPoseOf(const NominalState& x, const Eigen::Vector3d& gyro,
                      const Eigen::Vector3d& accel, const Eigen::Vector3d& gravity, double t) {
    SweepPose s;
    s.t = t;
    s.R = x.R;
    s.p = x.p;
    s.v = x.v;
    s.w = gyro - x.bg;
    s.a_map = x.R * (accel - x.ba) + gravity;  // as IntegrateNominal
    return s;
}

SweepDeskew::SweepDeskew(std::vector<SweepPose> poses) : poses_(std::move(poses)) {
    if (poses_.empty()) poses_.emplace_back();
}

void SweepDeskew::PoseAt(double t, Eigen::Matrix3d* R, Eigen::Vector3d* p) const {
    auto it = std::upper_bound(poses_.begin(), poses_.end(), t,
                               [](double x, const SweepPose& s) { return x < s.t; });
    if (it != poses_.begin()) --it;
    const SweepPose& k = *it;
    const double dt = t - k.t;
    *R = k.R * ExpSO3(k.w * dt);
    *p = k.p + k.v * dt + 0.5 * k.a_map * dt * dt;
}

Eigen::Vector3d SweepDeskew::ToEnd(double t, const Eigen::Vector3d& p_imu) const {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    PoseAt(t, &R, &p);
    const SweepPose& e = poses_.back();
    return e.R.transpose() * (R * p_imu + p - e.p);
}

}  // namespace spanbench::localizer
