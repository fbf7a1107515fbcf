// lio's deskew by back-propagation on a synthetic sweep: a platform turning at 0.5 rad/s and
// accelerating at 10 m/s sees fixed world points over 0.1 s; moved into the IMU frame at the
// sweep's end they are where that frame sees them (the held kinematics are exact for constant
// rate and acceleration). Without the deskew the same points are off by up to a metre.
#include <gtest/gtest.h>

#include <random>

#include "lio_deskew.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kRate = 200.0;                 // IMU samples per second
const Eigen::Vector3d kW(0.05, -0.1, 0.5);      // body rate [rad/s]
const Eigen::Vector3d kA(1.0, 0.5, -0.2);       // map-frame acceleration [m/s^2]
const Eigen::Vector3d kV0(10.0, 1.0, 0.0);      // [m/s]
const Eigen::Vector3d kP0(100.0, -20.0, 30.0);  // [m]

void TruePose(double t, Eigen::Matrix3d* R, Eigen::Vector3d* p) {
    *R = ExpSO3(Eigen::Vector3d(0.01, 0.02, 0.3)) * ExpSO3(kW * t);
    *p = kP0 + kV0 * t + 0.5 * kA * t * t;
}

// The sweep's poses every IMU sample from t = 0 to the end at 0.1 s, as the filter keeps them.
SweepDeskew Sweep(double t_end) {
    std::vector<SweepPose> poses;
    for (int k = 0;; ++k) {
        const double t = std::min(k / kRate, t_end);
        SweepPose s;
        s.t = t;
        TruePose(t, &s.R, &s.p);
        s.v = kV0 + kA * t;
        s.w = kW;
        s.a_map = kA;
        poses.push_back(s);
        if (t >= t_end) break;
    }
    return SweepDeskew(poses);
}

TEST(LioDeskew, BackPropagationPutsEveryPointWhereTheEndFrameSeesIt) {
    const double t_end = 0.0995;
    const SweepDeskew sweep = Sweep(t_end);
    Eigen::Matrix3d Re;
    Eigen::Vector3d pe;
    TruePose(t_end, &Re, &pe);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-60.0, 60.0), ut(0.0, t_end);
    double worst = 0.0, worst_raw = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector3d world = kP0 + Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
        const double t = ut(rng);
        Eigen::Matrix3d R;
        Eigen::Vector3d p;
        TruePose(t, &R, &p);
        const Eigen::Vector3d measured = R.transpose() * (world - p);  // IMU frame at t
        const Eigen::Vector3d expected = Re.transpose() * (world - pe);
        worst = std::max(worst, (sweep.ToEnd(t, measured) - expected).norm());
        worst_raw = std::max(worst_raw, (measured - expected).norm());
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(worst_raw, 0.5);  // the distortion the deskew removes
}

TEST(LioDeskew, PoseAtIntegratesFromTheSampleBefore) {
    const SweepDeskew sweep = Sweep(0.1);
    for (double t : {0.0, 0.0025, 0.05, 0.0731, 0.1}) {
        Eigen::Matrix3d R, Rt;
        Eigen::Vector3d p, pt;
        sweep.PoseAt(t, &R, &p);
        TruePose(t, &Rt, &pt);
        EXPECT_LT((p - pt).norm(), 1e-9) << t;
        EXPECT_LT(LogSO3(Rt.transpose() * R).norm(), 1e-9) << t;
    }
}

TEST(LioDeskew, SweepPoseOfHoldsTheUnbiasedReading) {
    NominalState x;
    x.R = ExpSO3(Eigen::Vector3d(0.0, 0.0, 0.5));
    x.ba = {0.1, 0.0, 0.0};
    x.bg = {0.0, 0.01, 0.0};
    const Eigen::Vector3d g(0, 0, -9.81);
    const SweepPose s = SweepPoseOf(x, {0.0, 0.01, 0.2}, {0.1, 0.0, 9.81}, g, 3.0);
    EXPECT_LT((s.w - Eigen::Vector3d(0, 0, 0.2)).norm(), 1e-12);
    EXPECT_LT(s.a_map.norm(), 1e-12);  // at rest: the accelerometer reads gravity plus its bias
    EXPECT_EQ(s.t, 3.0);
}

}  // namespace
}  // namespace spanbench::localizer
