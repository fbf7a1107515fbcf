// Flight trajectories: geometry relative to the conductors, smoothness, hover, derivatives.
#include "spanbench/sim/flight.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "spanbench/common/config_reader.hpp"

namespace spanbench::sim {
namespace {

FlightConfig Inspection(double speed_kmh = 30.0) {
    FlightConfig c;
    c.speed_kmh = speed_kmh;
    c.lateral_offset_m = 15.0;
    c.height_offset_m = -5.0;
    return c;
}

TEST(Flight, MidSpanSitsBesideAndBelowTheOuterPhase) {
    const worlds::World world = test::MiniCorridor();
    const FlightTrajectory traj(world, Inspection());
    // Find the time when the UAV passes x = 150 (mid first span).
    double t_mid = -1.0;
    for (double t = 0; t < traj.duration_s(); t += 0.05) {
        if (traj.At(t).T_world_body.translation().x() >= 150.0) {
            t_mid = t;
            break;
        }
    }
    ASSERT_GT(t_mid, 0.0);
    const Eigen::Vector3d p = traj.At(t_mid).T_world_body.translation();
    const worlds::Wire& outer = world.wires[2];  // phase 2: lateral +4 m (left)
    EXPECT_NEAR(p.y(), 4.0 + 15.0, 0.3);
    EXPECT_NEAR(p.z(), outer.curve.Z(150.0) - 5.0, 0.3);
    EXPECT_NEAR(traj.At(t_mid).velocity_world.norm(), 30.0 / 3.6, 0.05);
}

TEST(Flight, YawFollowsTheLine) {
    const worlds::World world = test::MiniCorridor();
    const FlightTrajectory traj(world, Inspection());
    const double T = traj.duration_s();
    const auto yaw = [&](double t) {
        const Eigen::Matrix3d R = traj.At(t).T_world_body.linear();
        return std::atan2(R(1, 0), R(0, 0));
    };
    EXPECT_NEAR(yaw(0.2 * T), 0.0, 1e-3);
    EXPECT_NEAR(yaw(0.85 * T), 20.0 * M_PI / 180.0, 1e-3);
}

TEST(Flight, DerivativesMatchFiniteDifferencesAndAccelerationIsContinuous) {
    const worlds::World world = test::MiniCorridor();
    FlightConfig c = Inspection(40.0);
    c.hover_at_towers_s = 3.0;
    const FlightTrajectory traj(world, c);
    const double h = 1e-4;
    double worst_jump = 0.0;
    Eigen::Vector3d prev_a = traj.At(0).acceleration_world;
    for (double t = 0.01; t < traj.duration_s() - 0.01; t += 0.01) {
        const BodyState s = traj.At(t), sp = traj.At(t + h), sm = traj.At(t - h);
        const Eigen::Vector3d v_fd =
            (sp.T_world_body.translation() - sm.T_world_body.translation()) / (2 * h);
        ASSERT_LT((v_fd - s.velocity_world).norm(), 1e-4) << t;
        const Eigen::Vector3d a_fd = (sp.velocity_world - sm.velocity_world) / (2 * h);
        ASSERT_LT((a_fd - s.acceleration_world).norm(), 1e-3) << t;
        worst_jump = std::max(worst_jump, (s.acceleration_world - prev_a).norm());
        prev_a = s.acceleration_world;
    }
    EXPECT_LT(worst_jump, 0.05);  // per 10 ms: no steps in the acceleration
    // The yaw acceleration is piecewise continuous (cubic knots): compare its integral.
    for (double t0 = 1.0; t0 + 0.5 < traj.duration_s(); t0 += 3.7) {
        double integral = 0.0;
        for (double t = t0; t < t0 + 0.5 - 1e-9; t += 1e-3) {
            integral += 0.5e-3 * (traj.At(t).angular_acceleration_body.z() +
                                  traj.At(t + 1e-3).angular_acceleration_body.z());
        }
        const double dw =
            traj.At(t0 + 0.5).angular_velocity_body.z() - traj.At(t0).angular_velocity_body.z();
        ASSERT_NEAR(integral, dw, 1e-5) << t0;
    }
}

TEST(Flight, HoversAtInnerTowers) {
    const worlds::World world = test::MiniCorridor();
    FlightConfig c = Inspection();
    c.hover_at_towers_s = 4.0;
    const FlightTrajectory with(world, c);
    const FlightTrajectory without(world, Inspection());
    EXPECT_GT(with.duration_s(), without.duration_s() + 4.0);
    double still = 0.0;  // time spent at rest near the middle tower
    for (double t = 0; t < with.duration_s(); t += 0.01) {
        const BodyState s = with.At(t);
        const double d =
            (s.T_world_body.translation().head<2>() - world.towers[1].base.head<2>()).norm();
        if (s.velocity_world.norm() == 0.0 && d < 25.0) still += 0.01;
    }
    EXPECT_NEAR(still, 4.0, 0.02);
}

TEST(Flight, BodyTiltsWithTheAccelerationAndRatesMatchTheRotation) {
    const worlds::World world = test::MiniCorridor();
    const FlightTrajectory traj(world, Inspection(40.0));
    // Mid take-off ramp: pitched forward by ≈ atan(a/g); at cruise: level.
    double t_peak = 0.0, a_peak = 0.0;
    for (double t = 0.0; t < 20.0; t += 0.01) {
        const double a = traj.At(t).acceleration_world.norm();
        if (a > a_peak) a_peak = a, t_peak = t;
    }
    const BodyState ramp = traj.At(t_peak);
    const Eigen::Vector3d z_b = ramp.T_world_body.linear().col(2);
    EXPECT_NEAR(std::acos(z_b.z()), std::atan(a_peak / 9.80665), 2e-3);
    EXPECT_GT(z_b.dot(ramp.velocity_world.normalized()), 0.0);  // thrust leans into the motion
    const Eigen::Vector3d z_cruise = traj.At(0.35 * traj.duration_s()).T_world_body.linear().col(2);
    EXPECT_NEAR(z_cruise.z(), 1.0, 1e-6);
    // ω_body = vee(Rᵀ Ṙ), checked against the rotation itself over ±1 ms.
    for (double t = 1.0; t < traj.duration_s() - 1.0; t += 1.3) {
        const Eigen::Matrix3d Rm = traj.At(t - 1e-3).T_world_body.linear();
        const Eigen::Matrix3d Rp = traj.At(t + 1e-3).T_world_body.linear();
        const Eigen::AngleAxisd d(Rm.transpose() * Rp);
        const Eigen::Vector3d w_fd = d.angle() * d.axis() / 2e-3;
        ASSERT_LT((w_fd - traj.At(t).angular_velocity_body).norm(), 1e-5) << t;
    }
}

TEST(Flight, BadConfigNamesFileLineAndKey) {
    config::Reader r = config::Reader::FromString("name: x\nspeed_kmh: 500\n", "f.yaml");
    try {
        LoadFlightConfig(r);
        FAIL() << "no error";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.key(), "speed_kmh");
    }
    config::Reader typo = config::Reader::FromString("speed_kmph: 20\n", "f.yaml");
    EXPECT_THROW(LoadFlightConfig(typo), config::ConfigError);
}

}  // namespace
}  // namespace spanbench::sim
