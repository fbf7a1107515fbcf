// The IMU's turn-on bias against the static alignment and the online estimate, on the
// simulator's IMU: a recorded static segment with a known bias gives the bias back, and
// imu_csm's heading stays bounded on a flight that starts with a hold.
#include <gtest/gtest.h>

#include <cmath>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/imu_bias.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/sim/imu_errors.hpp"

namespace spanbench {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<localizer::ImuSample> ToSamples(const std::vector<sim::ImuRecord>& imu) {
    std::vector<localizer::ImuSample> out;
    for (const auto& r : imu) out.push_back({r.t, r.gyro, r.accel});
    return out;
}

// Rocking about x: roll = A·sin(ωt) (a platform that is not still).
class Rocking : public sim::Trajectory {
  public:
    sim::BodyState At(double t) const override {
        sim::BodyState s;
        s.T_world_body.linear() =
            Eigen::AngleAxisd(0.05 * std::sin(3.0 * t), Eigen::Vector3d::UnitX())
                .toRotationMatrix();
        s.angular_velocity_body = Eigen::Vector3d(0.15 * std::cos(3.0 * t), 0.0, 0.0);
        s.angular_acceleration_body = Eigen::Vector3d(-0.45 * std::sin(3.0 * t), 0.0, 0.0);
        return s;
    }
    double duration_s() const override { return 10.0; }
};

// A 5 s recording at rest, tilted (8° roll, 3° pitch, 40° yaw), with a known turn-on bias.
TEST(ImuStaticAlignment, RecordedStaticSegmentGivesTheBiasBack) {
    const sim::ImuConfig imu;  // ADIS16448
    Eigen::Isometry3d T0 = Eigen::Isometry3d::Identity();
    T0.linear() = (Eigen::AngleAxisd(40 * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(3 * kDeg, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(8 * kDeg, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
    const sim::ConstantTwistTrajectory rest(T0, Eigen::Vector3d::Zero(), 0.0, 5.0);
    sim::ImuErrors e;
    e.gyro_bias = Eigen::Vector3d(0.21, -0.17, 0.12) * kDeg;
    e.accel_bias = Eigen::Vector3d(0.15, -0.12, 0.09);  // ≈ 16 mg
    const auto samples = ToSamples(sim::SimulateImu(rest, imu, 5, 5.0, &e, nullptr));
    const localizer::ImuBiasConfig c;
    const localizer::StaticAlignment a = localizer::AlignStatic(samples, T0.linear(), 9.80665, c);
    ASSERT_TRUE(a.ok);
    EXPECT_NEAR(a.duration_s, 5.0, 0.01);
    // The mean's σ: white noise σ_d/√T plus the bias random walk over the segment (√(T/3)).
    const double sg = std::sqrt(a.gyro_bias_cov(0, 0));
    const double sa = imu.accelerometer_noise_density / std::sqrt(5.0) +
                      imu.accelerometer_random_walk * std::sqrt(5.0 / 3.0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.gyro_bias[i], e.gyro_bias[i], 4.0 * sg) << i;
        EXPECT_NEAR(a.accel_bias[i], e.accel_bias[i], 4.0 * sa) << i;
    }
    std::printf("gyro bias error %.5f deg/s (sigma %.5f), accel %.4f m/s^2 (sigma %.4f)\n",
                (a.gyro_bias - e.gyro_bias).norm() / kDeg, sg / kDeg,
                (a.accel_bias - e.accel_bias).norm(), sa);
    EXPECT_LT(a.gyro_spread_ratio.maxCoeff(), 1.3);  // white noise only
    // Rocking by ±2.9° at 0.5 Hz: refused as not still.
    const auto moving = ToSamples(sim::SimulateImu(Rocking(), imu, 5, 5.0, &e, nullptr));
    EXPECT_FALSE(localizer::AlignStatic(moving, Eigen::Matrix3d::Identity(), 9.80665, c).ok);
}

// imu_csm on the inspection pass's first 13 s (3 s hold, then the ramp) with the ADIS16448's
// turn-on bias (σ 0.2°/s per axis; this seed's is printed): the heading error with the static
// alignment stays a fraction of the unaligned one's, which turns by the bias.
TEST(ImuCsmTurnOnBias, StartHoldBoundsTheHeadingError) {
    const worlds::World world = fixtures::DefaultWorld();
    sim::FlightSetup setup = fixtures::SingleRayFlight("inspect", 130);
    setup.flight.start_hold_s = 3.0;
    setup.conditions.sensor.gyro_bias_sigma_radps = 0.2 * kDeg;
    // The first seed whose drawn bias turns the heading by > 0.15°/s (a 1σ-ish draw).
    sim::ImuErrors e;
    for (setup.flight.seed = 1; setup.flight.seed < 100; ++setup.flight.seed) {
        e = sim::DrawImuErrors(setup.conditions.sensor, setup.imu, setup.flight.seed);
        if (std::abs(e.gyro_bias.z()) > 0.15 * kDeg) break;
    }
    std::printf("seed %llu: drawn gyro bias %.3f %.3f %.3f deg/s\n",
                static_cast<unsigned long long>(setup.flight.seed), e.gyro_bias.x() / kDeg,
                e.gyro_bias.y() / kDeg, e.gyro_bias.z() / kDeg);
    ASSERT_GT(std::abs(e.gyro_bias.z()), 0.15 * kDeg);
    sim::SimulatedFlight flight(world, setup);
    sim::FrameList frames(flight);
    auto config = std::get<localizer::ImuCsmLocalizerConfig>(localizer::DefaultConfig("imu_csm"));
    auto unaligned = config;
    unaligned.motion.bias.static_init = false;
    unaligned.motion.bias.online = false;
    const std::vector<loop::MethodSpec> methods = {{"imu_csm", "", config},
                                                   {"imu_csm", "", unaligned}};
    const localizer::PriorMap map;  // imu_csm matches scan to scan
    const auto runs = loop::Localize(frames, methods, map);
    const auto& gt = frames.record().groundtruth;
    double yaw[2] = {0.0, 0.0};
    for (int m = 0; m < 2; ++m) {
        for (std::size_t k = 0; k < gt.size(); ++k) {
            const Eigen::Matrix3d d =
                gt[k].T.rotation().transpose() * runs[m].estimate[k].T.rotation();
            yaw[m] = std::max(yaw[m], std::abs(localizer::YawOf(d)) / kDeg);
        }
    }
    std::printf("max heading error: aligned %.3f deg, unaligned %.3f deg\n", yaw[0], yaw[1]);
    EXPECT_GT(yaw[1], 1.0);  // 13 s at this bias
    EXPECT_LT(yaw[0], 0.4);
    EXPECT_LT(yaw[0], 0.25 * yaw[1]);
}

}  // namespace
}  // namespace spanbench
