// IMU model: noise-free samples integrate back to the trajectory; noise matches the densities.
#include "spanbench/sim/imu.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "spanbench/sim/flight.hpp"

namespace spanbench::sim {
namespace {

ImuConfig NoiseFree() {
    ImuConfig c;
    c.gyroscope_noise_density = c.gyroscope_random_walk = 0.0;
    c.accelerometer_noise_density = c.accelerometer_random_walk = 0.0;
    return c;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
    const double a = w.norm();
    if (a < 1e-12) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Strapdown integration from the true initial state (trapezoid on the rates).
void ExpectIntegratesBack(const Trajectory& traj, const ImuConfig& c, double t0, double t1) {
    const std::vector<ImuRecord> imu = SimulateImu(traj, c, 1, t1);
    const BodyState s0 = traj.At(t0);
    const Eigen::Matrix3d R_bi = c.T_body_imu.linear();
    const Eigen::Vector3d r = c.T_body_imu.translation();
    Eigen::Matrix3d R = s0.T_world_body.linear() * R_bi;  // R_world_imu
    Eigen::Vector3d p = s0.T_world_body * r;
    Eigen::Vector3d v =
        s0.velocity_world + s0.T_world_body.linear() * s0.angular_velocity_body.cross(r);
    const Eigen::Vector3d g(0, 0, -c.gravity_mps2);
    const double dt = 1.0 / c.rate_hz;
    std::size_t k = static_cast<std::size_t>(std::lround(t0 * c.rate_hz));
    for (; k + 1 < imu.size(); ++k) {
        const Eigen::Matrix3d R1 = R * Exp(0.5 * (imu[k].gyro + imu[k + 1].gyro) * dt);
        const Eigen::Vector3d a0 = R * imu[k].accel + g, a1 = R1 * imu[k + 1].accel + g;
        p += v * dt + (2.0 * a0 + a1) * dt * dt / 6.0;
        v += 0.5 * (a0 + a1) * dt;
        R = R1;
    }
    const double t_end = imu.back().t;
    const BodyState s1 = traj.At(t_end);
    const Eigen::Vector3d p_true = s1.T_world_body * r;
    const Eigen::Matrix3d R_true = s1.T_world_body.linear() * R_bi;
    EXPECT_LT((p - p_true).norm(), 0.02) << "after " << t_end - t0 << " s";
    EXPECT_LT(Eigen::AngleAxisd(R.transpose() * R_true).angle(), 1e-4);
}

TEST(Imu, NoiseFreeSamplesIntegrateBackToTheFlight) {
    const worlds::World world = test::MiniCorridor();
    FlightConfig f;
    f.speed_kmh = 40.0;
    const FlightTrajectory traj(world, f);
    ExpectIntegratesBack(traj, NoiseFree(), 0.0, traj.duration_s());
}

TEST(Imu, LeverArmAndMountRotationAreAccountedFor) {
    const ConstantTwistTrajectory turning(Eigen::Isometry3d::Identity(), Eigen::Vector3d(5, 0, 0),
                                          0.3, 30.0);
    ImuConfig c = NoiseFree();
    c.T_body_imu.translation() = Eigen::Vector3d(0.2, -0.1, 0.05);
    c.T_body_imu.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    ExpectIntegratesBack(turning, c, 0.0, 20.0);
}

TEST(Imu, StaticSpecificForceIsGravity) {
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        1.0);
    const ImuRecord r = TrueImu(still, NoiseFree(), 0.5);
    EXPECT_NEAR(r.accel.z(), 9.80665, 1e-12);
    EXPECT_NEAR(r.accel.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(r.gyro.norm(), 0.0, 1e-12);
}

// Overlapping Allan variance of one channel at cluster size m.
double AllanVariance(const std::vector<double>& x, int m, double dt) {
    std::vector<double> theta(x.size() + 1, 0.0);  // integrated signal
    for (std::size_t i = 0; i < x.size(); ++i) theta[i + 1] = theta[i] + x[i] * dt;
    const double tau = m * dt;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k + 2 * m < theta.size(); ++k, ++n) {
        const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
        sum += d * d;
    }
    return sum / (2.0 * tau * tau * n);
}

TEST(Imu, AllanDeviationMatchesTheDensities) {
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        4000.0);
    ImuConfig c;  // ADIS16448 defaults, 200 Hz
    c.vibration_multiplier = 2.0;
    const double dt = 1.0 / c.rate_hz;
    const double N[2] = {c.vibration_multiplier * c.gyroscope_noise_density,
                         c.vibration_multiplier * c.accelerometer_noise_density};
    const double K[2] = {c.gyroscope_random_walk, c.accelerometer_random_walk};
    const double taus[2] = {0.1, 40.0};
    // Allan variance averaged over 3 axes and 6 seeds of 800 s static records.
    double avar[2][2] = {{0, 0}, {0, 0}};  // [sensor][tau]
    int records = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const std::vector<ImuRecord> imu = SimulateImu(still, c, seed, 800.0);
        for (int axis = 0; axis < 3; ++axis, ++records) {
            std::vector<double> x[2] = {std::vector<double>(imu.size()),
                                        std::vector<double>(imu.size())};
            for (std::size_t i = 0; i < imu.size(); ++i) {
                x[0][i] = imu[i].gyro[axis];
                x[1][i] = imu[i].accel[axis] - (axis == 2 ? c.gravity_mps2 : 0.0);
            }
            for (int s = 0; s < 2; ++s) {
                for (int k = 0; k < 2; ++k) {
                    avar[s][k] += AllanVariance(x[s], static_cast<int>(taus[k] / dt), dt);
                }
            }
        }
    }
    for (int s = 0; s < 2; ++s) {
        for (int k = 0; k < 2; ++k) {
            // σ²(τ) = N²/τ + K²τ/3: white noise plus rate random walk.
            const double expected = N[s] * N[s] / taus[k] + K[s] * K[s] * taus[k] / 3.0;
            const double ratio = std::sqrt(avar[s][k] / records / expected);
            EXPECT_NEAR(ratio, 1.0, k == 0 ? 0.03 : 0.15) << "sensor " << s << " tau " << taus[k];
        }
    }
}

}  // namespace
}  // namespace spanbench::sim
