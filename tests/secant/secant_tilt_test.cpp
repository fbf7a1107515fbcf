// secant's tilt filter during a speed ramp: the accelerometer's tilt reference is the specific
// force less the linear acceleration (f - a = g), a from the velocity estimate's change.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {
namespace {

// Level flight: 1 s at 5 m/s, then 1.5 m/s² forward for 6 s; a perfect IMU, the true pose
// given every 0.1 s. Uncompensated, the filter levels towards the thrust vector, atan(1.5/g)
// = 8.7° (a 2.5 s filter here, to keep the test short; the default's 250 s only slows it).
double WorstTiltErrorDeg(MotionConfig motion) {
    motion.tilt_gain = 0.002;
    const double g = motion.gravity_mps2, a = 1.5, v0 = 5.0;
    auto x = [&](double t) { return v0 * t + (t > 1.0 ? 0.5 * a * (t - 1) * (t - 1) : 0.0); };
    LocalizerInit init;
    init.v_map0 = Eigen::Vector3d(v0, 0, 0);
    MotionModel model(motion, init);
    double worst = 0.0;
    for (int k = 1; k <= 70; ++k) {
        std::vector<ImuSample> imu;
        for (int i = 20 * (k - 1); i <= 20 * k; ++i) {
            if (k > 1 && i == 20 * (k - 1)) continue;
            ImuSample s;
            s.t = i / 200.0;
            s.accel = Eigen::Vector3d(s.t > 1.0 ? a : 0.0, 0, g);
            imu.push_back(s);
        }
        model.AddImu(imu);
        const double t = 0.1 * k;
        const Eigen::Vector3d up = model.Attitude(t) * Eigen::Vector3d::UnitZ();
        worst = std::max(worst, std::acos(std::min(1.0, up.z())) * 180.0 / M_PI);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation().x() = x(t);
        model.Correct(t, T);
    }
    return worst;
}

TEST(SecantTilt, SpeedRampDoesNotTiltTheVertical) {
    const auto secant = std::get<SecantLocalizerConfig>(DefaultConfig("secant"));
    const double worst = WorstTiltErrorDeg(secant.motion);
    EXPECT_LT(worst, 0.5);
    // The baseline imu_csm keeps the uncompensated filter of the paper's comparison.
    const auto imu_csm = std::get<ImuCsmLocalizerConfig>(DefaultConfig("imu_csm"));
    EXPECT_GT(WorstTiltErrorDeg(imu_csm.motion), 5.0);
}

}  // namespace
}  // namespace spanbench::localizer
