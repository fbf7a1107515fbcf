// The mapping poses' error models: the survey model's Gauss-Markov statistics (σ, correlation
// over its time constant), its fixed boresight, and the iid model as it always was.
#include <gtest/gtest.h>

#include <cmath>

#include "spanbench/loop/map.hpp"
#include "spanbench/worlds/random.hpp"

namespace spanbench::loop {
namespace {

Eigen::Isometry3d SensorPose(double t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(3.0 * t, 20.0, 40.0);  // 3 m/s along x
    T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
}

// The error at the sensor's position: the world-frame displacement of the sensor origin.
Eigen::Vector3d PositionError(const Eigen::Isometry3d& N, double t) {
    return N * SensorPose(t).translation() - SensorPose(t).translation();
}

TEST(MapNoise, SurveyErrorHasItsSigmaAndCorrelationTime) {
    MapNoise n;  // survey defaults, no per-frame noise and no mounting error: GM only
    n.frame_sigma_m = n.frame_sigma_deg = 0.0;
    n.boresight_sigma_deg = n.lever_arm_sigma_m = 0.0;
    const int seeds = 400;
    const double dt = 1.0, tau = n.correlation_s;
    double s2x = 0, s2z = 0, c_tau = 0, s2_tau = 0, c_short = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        MapNoiseProcess p(n, seed);
        Eigen::Vector3d at0, at1, at_tau;
        for (int k = 0; k <= static_cast<int>(tau / dt); ++k) {
            const double t = k * dt;
            const Eigen::Vector3d e = PositionError(p.Next(t, SensorPose(t)), t);
            if (k == 0) at0 = e;
            if (k == 1) at1 = e;
            at_tau = e;
        }
        s2x += at0.x() * at0.x(), s2z += at0.z() * at0.z();
        c_tau += at0.x() * at_tau.x(), s2_tau += at_tau.x() * at_tau.x();
        c_short += at0.x() * at1.x();
    }
    // σ of a 400-sample estimate: ±7 % (2σ); the correlation's: about ±0.1.
    EXPECT_NEAR(std::sqrt(s2x / seeds), n.horizontal_sigma_m, 0.15 * n.horizontal_sigma_m);
    EXPECT_NEAR(std::sqrt(s2z / seeds), n.vertical_sigma_m, 0.15 * n.vertical_sigma_m);
    EXPECT_NEAR(std::sqrt(s2_tau / seeds), n.horizontal_sigma_m, 0.15 * n.horizontal_sigma_m);
    EXPECT_NEAR(c_tau / std::sqrt(s2x * s2_tau), std::exp(-1.0), 0.12);
    EXPECT_GT(c_short / s2x, 0.97);  // one second apart: nearly the same error
}

TEST(MapNoise, BoresightAndLeverArmAreFixedPerMap) {
    MapNoise n;
    n.frame_sigma_m = n.frame_sigma_deg = 0.0;
    n.horizontal_sigma_m = n.vertical_sigma_m = 0.0;
    n.roll_pitch_sigma_deg = n.heading_sigma_deg = 0.0;
    MapNoiseProcess p(n, 3);
    const Eigen::Isometry3d B0 =
        SensorPose(0).inverse() * p.Next(0.0, SensorPose(0)) * SensorPose(0);
    for (int k = 1; k < 20; ++k) {
        const double t = 0.1 * k;
        const Eigen::Isometry3d B =
            SensorPose(t).inverse() * p.Next(t, SensorPose(t)) * SensorPose(t);
        EXPECT_TRUE(B.isApprox(B0, 1e-9)) << k;
    }
    EXPECT_GT(B0.translation().norm(), 1e-4);  // a lever-arm error is there
    MapNoiseProcess other(n, 4);
    const Eigen::Isometry3d B1 =
        SensorPose(0).inverse() * other.Next(0.0, SensorPose(0)) * SensorPose(0);
    EXPECT_FALSE(B1.isApprox(B0, 1e-9));  // and differs between maps
}

// The iid model: T * E_k * T^-1 with E_k drawn from the (seed, frame) stream, as before.
TEST(MapNoise, IidModelIsTheIndependentPerFrameError) {
    MapNoise n;
    n.model = MapNoiseModel::kIid;
    MapNoiseProcess p(n, 7);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Isometry3d T = SensorPose(0.1 * k);
        random::Stream rng(random::Key(7, 0x4D4150, k));
        Eigen::Vector3d t(rng.Normal(), rng.Normal(), rng.Normal());
        Eigen::Vector3d r(rng.Normal(), rng.Normal(), rng.Normal());
        r *= n.frame_sigma_deg * M_PI / 180.0;
        Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
        E.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
        E.translation() = n.frame_sigma_m * t;
        EXPECT_TRUE(p.Next(0.1 * k, T).isApprox(T * E * T.inverse(), 1e-12)) << k;
    }
}

}  // namespace
}  // namespace spanbench::loop
