// Height policies' geometry on a corridor with towers of different heights, the multirotor's
// flight through MakeFlightTrajectory (wind, gusts, jitter), and the IMU's consistency with it:
// strapdown integration of the noise-free specific force and rate reproduces the trajectory.
#include "spanbench/sim/flight_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fixtures.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/conditions.hpp"
#include "spanbench/sim/controlled_flight.hpp"
#include "spanbench/sim/imu.hpp"

namespace spanbench::sim {
namespace {

// Two straight 300 m spans along x, attachments at 30, 40 and 30 m (phases at y = −4, 0, +4).
worlds::World Hilly() {
    worlds::World w;
    const double z[3] = {30.0, 40.0, 30.0};
    for (int i = 0; i < 3; ++i) {
        worlds::Tower t;
        t.id = i;
        t.base = Eigen::Vector3d(300.0 * i, 0, 0);
        t.height_m = z[i] + 2.0;
        w.towers.push_back(t);
    }
    test::AddQuad(w, {-200, -300, 0}, {800, -300, 0}, {800, 300, 0}, {-200, 300, 0},
                  worlds::Label::kTerrain);
    for (int span = 0; span < 2; ++span) {
        for (int phase = 0; phase < 3; ++phase) {
            const double y = 4.0 * (phase - 1);
            const int id =
                test::AddWire(w, Eigen::Vector3d(300.0 * span, y, z[span]),
                              Eigen::Vector3d(300.0 * (span + 1), y, z[span + 1]), 1200.0, 0.022);
            w.wires[id].span = span, w.wires[id].phase = phase;
        }
    }
    return w;
}

FlightConfig Pass() {
    FlightConfig c;
    c.speed_kmh = 36.0;
    c.lateral_offset_m = 15.0;
    c.height_offset_m = -5.0;
    return c;
}

// Height of the path where it crosses x (the path runs along y = 19).
double HeightAt(const Trajectory& t, double x) {
    double lo = 0.0, hi = t.duration_s();
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (t.At(mid).T_world_body.translation().x() < x ? lo : hi) = mid;
    }
    return t.At(lo).T_world_body.translation().z();
}

TEST(HeightPolicy, SagStraightAndConstantGeometry) {
    const worlds::World w = Hilly();
    const FlightTrajectory sag(w, Pass()), straight(w, Pass(), HeightPolicy::kStraight),
        level(w, Pass(), HeightPolicy::kConstant);
    const worlds::Wire& outer = w.wires[2];  // phase 2 of span 0: y = +4, the left side
    for (const double x : {75.0, 150.0, 225.0}) {
        EXPECT_NEAR(HeightAt(sag, x), outer.curve.Z(x) - 5.0, 0.2) << x;  // smoothing: ~0.12 m
        EXPECT_NEAR(HeightAt(straight, x), 30.0 + 10.0 * x / 300.0 - 5.0, 0.05) << x;
        EXPECT_NEAR(HeightAt(level, x), 30.0, 1e-9) << x;  // mean of 25, 35, 35, 25
    }
    // Mid-span the straight leg sits above the sagging one by the sag (below the chord).
    const double chord = 0.5 * (30.0 + 40.0);
    EXPECT_NEAR(HeightAt(straight, 150.0) - HeightAt(sag, 150.0), chord - outer.curve.Z(150.0),
                0.2);
    EXPECT_GT(chord - outer.curve.Z(150.0), 8.0);
    EXPECT_STREQ(HeightPolicyName(HeightPolicy::kStraight), "straight");
}

TEST(FlightControlConfig, PresetsAndBadValuesNameTheKey) {
    const std::string dir = std::string(SPANBENCH_SOURCE_DIR) + "/configs/conditions/";
    EXPECT_TRUE(LoadConditionsFile(dir + "ideal.yaml").uav.Ideal());
    const FlightControlConfig d = LoadConditionsFile(dir + "default.yaml").uav;
    EXPECT_EQ(d.model, FlightModel::kMultirotor);
    EXPECT_EQ(d.height_policy, HeightPolicy::kStraight);
    EXPECT_NEAR(d.max_tilt_rad, M_PI / 4, 1e-15);
    const auto fails = [](const std::string& text, const std::string& key) {
        config::Reader r = config::Reader::FromString(text, "c.yaml");
        try {
            LoadConditions(r);
        } catch (const config::ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
            EXPECT_EQ(e.line(), 2) << text;
            return;
        }
        ADD_FAILURE() << "accepted: " << text;
    };
    fails("uav:\n  height_policy: sideways\n", "height_policy");
    fails("uav:\n  max_tilt_deg: 90\n", "max_tilt_deg");
    fails("uav:\n  xy: {position_p: 0}\n", "position_p");
    fails("uav:\n  gusts: true\n", "gusts");
    // Integrated slower than the IMU samples it: refused.
    FlightControlConfig slow = d;
    slow.rate_hz = 200.0;
    EXPECT_THROW(MakeFlightTrajectory(Hilly(), Pass(), slow, {}, 400.0), std::invalid_argument);
    EXPECT_NO_THROW(MakeFlightTrajectory(Hilly(), Pass(), slow, {}, 200.0));
}

TEST(YawPolicy, CrabAngleOfTheMeanAirVelocity) {
    const Eigen::Vector3d v(5, 0, 0), wind(0, 5, 0);
    EXPECT_NEAR(YawTarget(YawPolicy::kAlongLine, 0.3, v, wind, 1.0), 0.3, 0.0);
    EXPECT_NEAR(YawTarget(YawPolicy::kIntoWind, 0.0, v, Eigen::Vector3d(0, 2, 0), 1.0),
                -std::atan(0.4), 1e-12);
    EXPECT_NEAR(YawTarget(YawPolicy::kIntoWind, 0.0, v, wind, 0.5), -0.5, 1e-12);  // clamped
    // Hovering: the along-path air speed is floored at 1 m/s.
    EXPECT_NEAR(YawTarget(YawPolicy::kIntoWind, 0.0, Eigen::Vector3d::Zero(),
                          Eigen::Vector3d(0, -0.5, 0), 1.5),
                std::atan(0.5), 1e-12);
    // From 200°: blowing towards 20° east of north.
    worlds::ConductorWeather weather;
    weather.wind_speed_mps = 2.0, weather.wind_from_deg = 200.0;
    const Eigen::Vector3d W = WindVector(weather);
    EXPECT_NEAR(W.x(), 2.0 * std::sin(20.0 * M_PI / 180), 1e-12);
    EXPECT_NEAR(W.y(), 2.0 * std::cos(20.0 * M_PI / 180), 1e-12);
}

FlightControlConfig Windy() {
    FlightControlConfig c;
    c.model = FlightModel::kMultirotor;
    c.height_policy = HeightPolicy::kStraight;
    return c;
}

worlds::ConductorWeather Breeze(double speed) {
    worlds::ConductorWeather w;
    w.wind_speed_mps = speed, w.wind_from_deg = 200.0;
    return w;
}

TEST(ControlledFlight, FollowsItsPathWithGustJitterAndIsSeeded) {
    const worlds::World w = Hilly();
    FlightControlConfig steady = Windy();
    steady.turbulence = false;
    const auto calm = MakeFlightTrajectory(w, Pass(), Windy(), Breeze(0.0));
    const auto mean_only = MakeFlightTrajectory(w, Pass(), steady, Breeze(5.0));
    const auto gusty = MakeFlightTrajectory(w, Pass(), Windy(), Breeze(5.0));
    const auto again = MakeFlightTrajectory(w, Pass(), Windy(), Breeze(5.0));
    const FlightTrajectory plan(w, Pass(), HeightPolicy::kStraight);
    const auto* g = dynamic_cast<const ControlledFlight*>(gusty.get());
    ASSERT_NE(g, nullptr);
    // ~25 m above ground: σ_w = 0.1·W20, W20 = 5·ln(6.096/z0)/ln(25/z0).
    EXPECT_NEAR(g->turbulence().sigma_w, 0.1 * WindAt20Ft(5.0, 30.0 - 5.0, 0.0457), 0.01);
    double calm_err = 0.0, mean_err = 0.0, jitter = 0.0;
    int n = 0;
    for (double t = 0.0; t < plan.duration_s(); t += 0.1, ++n) {
        const Eigen::Vector3d p = plan.At(t).T_world_body.translation();
        const Eigen::Vector3d q = mean_only->At(t).T_world_body.translation();
        calm_err += (calm->At(t).T_world_body.translation() - p).squaredNorm();
        mean_err += (q - p).squaredNorm();
        const BodyState s = gusty->At(t);
        jitter += (s.T_world_body.translation() - q).squaredNorm();
        EXPECT_EQ(s.T_world_body.matrix(), again->At(t).T_world_body.matrix());
    }
    calm_err = std::sqrt(calm_err / n), mean_err = std::sqrt(mean_err / n);
    jitter = std::sqrt(jitter / n);
    // Still air: the drag lag of the ramps and the legs' corners only (the integral trims the
    // cruise drag); the mean wind adds little; the gusts add jitter. Measured 0.27, 0.27 and
    // 0.08 m RMS.
    EXPECT_LT(calm_err, 0.35);
    EXPECT_LT(mean_err, 0.4);
    EXPECT_GT(jitter, 0.03);
    EXPECT_LT(jitter, 1.0);
    const auto other = MakeFlightTrajectory(
        w,
        [] {
            FlightConfig c = Pass();
            c.seed = 2;
            return c;
        }(),
        Windy(), Breeze(5.0));
    EXPECT_NE(other->At(30.0).T_world_body.matrix(), gusty->At(30.0).T_world_body.matrix());
}

TEST(ControlledFlight, StrapdownIntegrationOfTheTrueImuReproducesTheTrajectory) {
    const worlds::World w = Hilly();
    const auto flight = MakeFlightTrajectory(w, Pass(), Windy(), Breeze(6.0));
    ImuConfig imu;
    imu.T_body_imu.translation() = Eigen::Vector3d(0.12, -0.05, -0.08);  // lever arm
    imu.T_body_imu.linear() =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const auto pose = [&](double t) { return flight->At(t).T_world_body * imu.T_body_imu; };
    const auto imu_velocity = [&](double t) {
        const BodyState s = flight->At(t);
        return Eigen::Vector3d(s.velocity_world +
                               s.T_world_body.linear() *
                                   s.angular_velocity_body.cross(imu.T_body_imu.translation()));
    };
    // RK4 at 1 kHz on R' = R[ω]×, v' = R·f + g, p' = v from t0 to t0 + 40 s (cruise and ramp).
    const double t0 = 2.0, h = 1e-3;
    Eigen::Matrix3d R = pose(t0).linear();
    Eigen::Vector3d p = pose(t0).translation(), v = imu_velocity(t0);
    const Eigen::Vector3d g(0, 0, -imu.gravity_mps2);
    const auto skew = [](const Eigen::Vector3d& x) {
        Eigen::Matrix3d m;
        m << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
        return m;
    };
    struct D {
        Eigen::Matrix3d R;
        Eigen::Vector3d v, p;
    };
    const auto deriv = [&](double t, const D& x) {
        const ImuRecord m = TrueImu(*flight, imu, t);
        return D{x.R * skew(m.gyro), x.R * m.accel + g, x.v};
    };
    const int steps = 40000;
    for (int i = 0; i < steps; ++i) {
        const double t = t0 + i * h;
        const D x{R, v, p};
        const D k1 = deriv(t, x);
        const D k2 = deriv(t + h / 2, {R + h / 2 * k1.R, v + h / 2 * k1.v, p + h / 2 * k1.p});
        const D k3 = deriv(t + h / 2, {R + h / 2 * k2.R, v + h / 2 * k2.v, p + h / 2 * k2.p});
        const D k4 = deriv(t + h, {R + h * k3.R, v + h * k3.v, p + h * k3.p});
        R += h / 6 * (k1.R + 2 * k2.R + 2 * k3.R + k4.R);
        v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
        p += h / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
        R = svd.matrixU() * svd.matrixV().transpose();
    }
    const Eigen::Isometry3d truth = pose(t0 + steps * h);
    const double travelled = (truth.translation() - pose(t0).translation()).norm();
    EXPECT_GT(travelled, 300.0);
    // Measured: 1.2e-6 m, 3e-8 m/s, 2e-14 rad (RK4's own error; α is a central difference).
    EXPECT_LT((p - truth.translation()).norm(), 1e-5);
    EXPECT_LT((v - imu_velocity(t0 + steps * h)).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(R.transpose() * truth.linear()).angle(), 1e-10);
}

}  // namespace
}  // namespace spanbench::sim

namespace spanbench::sim {
namespace {

// start_hold_s: at rest in the start pose for the hold, then the flight without a hold shifted
// by it, kinematic and multirotor (its gusts start after the hold).
TEST(FlightStartHold, StillForTheHoldThenTheSameFlightShifted) {
    const worlds::World w = Hilly();
    FlightConfig held = Pass();
    held.start_hold_s = 4.0;
    for (const FlightControlConfig& control : {FlightControlConfig{}, Windy()}) {
        const auto a = MakeFlightTrajectory(w, Pass(), control, Breeze(5.0));
        const auto b = MakeFlightTrajectory(w, held, control, Breeze(5.0));
        EXPECT_NEAR(b->duration_s(), a->duration_s() + 4.0, 1e-9);
        const BodyState s0 = b->At(0.0);
        for (double t : {0.0, 1.3, 3.7}) {  // kinematic: tilts 0.25 s before the ramp
            const BodyState s = b->At(t);
            EXPECT_TRUE(s.T_world_body.isApprox(s0.T_world_body, 1e-15)) << t;
            EXPECT_EQ(s.velocity_world.norm() + s.acceleration_world.norm() +
                          s.angular_velocity_body.norm(),
                      0.0)
                << t;
        }
        EXPECT_LT((s0.T_world_body.translation() - a->At(0.0).T_world_body.translation()).norm(),
                  1e-9);
        for (double t : {5.0, 20.0, 40.0}) {
            EXPECT_LT(
                (b->At(t + 4.0).T_world_body.translation() - a->At(t).T_world_body.translation())
                    .norm(),
                1e-6)
                << t;
        }
    }
}

}  // namespace
}  // namespace spanbench::sim
