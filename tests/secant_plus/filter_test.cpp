// secant_plus on an analytic catenary: synthetic scans of a single wire along x and an IMU with
// a known constant accelerometer bias; the along-span null direction of one parabola.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eskf.hpp"
#include "secant_plus_localizer.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/wire_fit.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kA = 1500.0;  // catenary parameter [m]
constexpr double kZ0 = 30.0;   // low point height [m]

double WireZ(double x) { return kZ0 + kA * (std::cosh(x / kA) - 1.0); }
double WireSlope(double x) { return std::sinh(x / kA); }

// The wire z = WireZ(x) at y = 0, x in [-250, 250], fitted as the map builder would; the map
// off the true wire by `offset`.
PriorMap CatenaryMap(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= 500; ++i) {
        pts.push_back(Eigen::Vector3d(-250.0 + i, 0.0, WireZ(-250.0 + i)) + offset);
    }
    WireFitConfig fit;
    fit.error_threshold_m = 0.002;
    const WireFitResult r = FitWire(pts, fit);
    EXPECT_TRUE(r.ok);
    PriorMap map;
    map.wires.push_back(r.model);
    return map;
}

// The sensor flies along x at `speed`, 15 m to the side and 5 m below the low point, level,
// yawing as yaw_amplitude * sin(2 pi t / yaw_period_s) (lidar = IMU = body).
struct Flight {
    double x0 = -120.0, speed = 8.0;
    double yaw_amplitude = 0.0, yaw_period_s = 10.0;
    Eigen::Vector3d Position(double t) const { return {x0 + speed * t, -15.0, kZ0 - 5.0}; }
    double Yaw(double t) const { return yaw_amplitude * std::sin(2.0 * M_PI * t / yaw_period_s); }
    double YawRate(double t) const {
        return yaw_amplitude * 2.0 * M_PI / yaw_period_s * std::cos(2.0 * M_PI * t / yaw_period_s);
    }
    Eigen::Matrix3d R(double t) const {
        return Eigen::AngleAxisd(Yaw(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
};

// One revolution (0.1 s): wire points every 0.5 m within 60 m along, each at its own time.
LidarFrame WireScan(const Flight& f, double t0, std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 0.03);
    LidarFrame frame;
    frame.t_start = t0;
    const Eigen::Vector3d s0 = f.Position(t0);
    for (int i = 0; i < 240; ++i) {
        const double x = s0.x() - 60.0 + 0.5 * i;
        const double tau = 0.1 * i / 240.0;
        const Eigen::Vector3d w(x, 0.0, WireZ(x));
        LidarPoint p;
        const Eigen::Vector3d d = f.R(t0 + tau).transpose() * (w - f.Position(t0 + tau));
        p.p = (d + d.normalized() * n(rng)).cast<float>();
        p.time_s = float(tau);
        frame.points.push_back(p);
    }
    return frame;
}

// IMU samples in (t_from, t_to]: specific force R^T (0, 0, g) + bias (no linear acceleration),
// the yaw rate, ADIS16448 white noise.
std::vector<ImuSample> Imu(const Flight& f, double t_from, double t_to, const Eigen::Vector3d& bias,
                           double g, const EskfNoiseConfig& noise, std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double rate = 200.0;
    const double sa = noise.accelerometer_noise_density * std::sqrt(rate);
    const double sg = noise.gyroscope_noise_density * std::sqrt(rate);
    std::vector<ImuSample> out;
    for (long k = std::lround(std::floor(t_from * rate)) + 1; k / rate <= t_to + 1e-9; ++k) {
        ImuSample s;
        s.t = k / rate;
        s.accel = f.R(s.t).transpose() * Eigen::Vector3d(0, 0, g) + bias +
                  sa * Eigen::Vector3d(n(rng), n(rng), n(rng));
        s.gyro =
            Eigen::Vector3d(0, 0, f.YawRate(s.t)) + sg * Eigen::Vector3d(n(rng), n(rng), n(rng));
        out.push_back(s);
    }
    return out;
}

TEST(SecantPlusFilter, RecoversAConstantAccelerometerBiasOnAnAnalyticCatenary) {
    const PriorMap map = CatenaryMap();
    // One wire constrains neither tilt well (the null direction below): a horizontal bias and a
    // tilt both read as a horizontal acceleration. Yawing +-40 deg turns the body-frame bias in
    // the map while a tilt error stays put, which separates them.
    Flight flight;
    flight.yaw_amplitude = 40.0 * M_PI / 180.0;
    auto config = std::get<SecantPlusLocalizerConfig>(DefaultConfig("secant_plus"));
    config.imu.accel_bias_sigma_mps2 = 0.1;  // the bias below is well inside the prior
    config.measurement.map_sigma_m = 0.0;    // the analytic map is exact (fit error 2 mm)
    LocalizerInit init;
    init.T_map_lidar0.translation() = flight.Position(0.0);
    init.v_map0 = {flight.speed, 0.0, 0.0};
    SecantPlusLocalizer loc(config, map, init);
    const Eigen::Vector3d bias(0.05, 0.0, 0.0);  // body x, along the span at yaw 0
    std::mt19937 rng(11);
    double max_err = 0.0;
    for (int frame = 0; frame < 300; ++frame) {  // 30 s, 240 m
        const double t0 = 0.1 * frame;
        // Samples after the previous frame's end up to this frame's end.
        const std::vector<ImuSample> imu =
            Imu(flight, t0, t0 + 0.1, bias, config.imu.gravity_mps2, config.imu, rng);
        const FrameResult r = loc.process(WireScan(flight, t0, rng), imu);
        max_err = std::max(max_err, (r.T_map_lidar.translation() - flight.Position(t0)).norm());
    }
    const Eigen::Vector3d ba = loc.filter().x().ba;
    const double sigma = std::sqrt(loc.filter().P()(eskf::kBa, eskf::kBa));
    std::printf("bias estimate (%.4f, %.4f, %.4f) m/s^2, sigma_x %.4f; max position error %.3f m\n",
                ba.x(), ba.y(), ba.z(), sigma, max_err);
    EXPECT_NEAR(ba.x(), bias.x(), 0.01);                  // 20 % of the bias, 2 mg
    EXPECT_LT(std::abs(ba.x() - bias.x()), 3.0 * sigma);  // and consistent with its sigma
    EXPECT_LT((ba - bias).tail<2>().norm(), 0.01);
    EXPECT_LT(max_err, 1.0);
}

// A map wire 0.15 m to the side and 0.1 m low, constant: the scans pull the estimate towards
// that offset, which no number of scans removes. Its map error a consider parameter (sigma 0.1 m),
// the filter's lateral and vertical sigma stay at least the map's and cover the error; drawn
// afresh every scan, 10 Hz averages it away and the covariance shrinks far below it.
TEST(SecantPlusFilter, ConstantMapOffsetStaysInTheCovariance) {
    const Eigen::Vector3d offset(0.0, 0.15, -0.1);
    const PriorMap map = CatenaryMap(offset);
    const Flight flight;
    for (bool persists : {true, false}) {
        auto config = std::get<SecantPlusLocalizerConfig>(DefaultConfig("secant_plus"));
        config.measurement.map_error_persists = persists;
        config.measurement.map_error_length_m = 1e9;  // constant, as here
        // The offset alone: persistent shape states would carry it too (g ~ 1 mid-curve).
        config.measurement.sag_temperature_sigma_k = config.measurement.swing_sigma_deg = 0.0;
        const double sigma_map = config.measurement.map_sigma_m;
        LocalizerInit init;
        init.T_map_lidar0.translation() = flight.Position(0.0);
        init.v_map0 = {flight.speed, 0.0, 0.0};
        auto loc = MakeLocalizer(config, map, init);
        std::mt19937 rng(5);
        FrameResult r;
        for (int frame = 0; frame < 100; ++frame) {  // 10 s, 80 m
            const double t0 = 0.1 * frame;
            r = loc->process(WireScan(flight, t0, rng),
                             Imu(flight, t0, t0 + 0.1, Eigen::Vector3d::Zero(),
                                 config.imu.gravity_mps2, config.imu, rng));
        }
        const Eigen::Vector2d e = (r.T_map_lidar.translation() - flight.Position(9.9)).tail<2>();
        const Eigen::Matrix2d S = r.covariance.block<2, 2>(1, 1);  // (y, z)
        const double nees = e.dot(S.ldlt().solve(e)) / 2.0;
        std::printf("%s: error (y, z) (%.3f, %.3f) m, sigma (%.3f, %.3f) m, NEES per dof %.2f\n",
                    persists ? "consider" : "fresh every scan", e.x(), e.y(), std::sqrt(S(0, 0)),
                    std::sqrt(S(1, 1)), nees);
        // Most of the map's offset stays in the estimate (the start pose's prior keeps a part).
        EXPECT_GT(e.dot(offset.tail<2>()), 0.5 * offset.tail<2>().squaredNorm());
        if (persists) {
            EXPECT_GT(std::sqrt(S(0, 0)), 0.9 * sigma_map);
            EXPECT_GT(std::sqrt(S(1, 1)), 0.9 * sigma_map);
            EXPECT_LT(std::sqrt(S(0, 0)), 1.5 * sigma_map);
            EXPECT_LT(nees, 3.0);
        } else {
            EXPECT_LT(std::sqrt(S(0, 0)), 0.5 * sigma_map);
            EXPECT_GT(nees, 3.0);
        }
    }
}

// For z = h(x) with h'' = 1/a, a shift dx along the span moves the wire's points as a rotation
// of dx/a about the horizontal axis across the span (-y here: (-y) x d = (-d_z, 0, d_x)) plus a
// height offset h'(x_s) dx, up to the second-order term h'(x) d_z dx / a. In (translation,
// map-frame rotation) the null direction is (1, 0, h'(x_s), 0, -1/a, 0).
TEST(SecantPlusFilter, WeakestDirectionOfOneWireIsTheParabolasNullDirection) {
    const PriorMap map = CatenaryMap();
    Flight flight;
    flight.x0 = 150.0;  // where the slope is 0.1
    LocalizerInit init;
    init.T_map_lidar0.translation() = flight.Position(0.0);
    init.v_map0 = {flight.speed, 0.0, 0.0};
    auto loc = MakeLocalizer(DefaultConfig("secant_plus"), map, init);
    std::mt19937 rng(2);
    const FrameResult r = loc->process(WireScan(flight, 0.0, rng), {});
    ASSERT_TRUE(r.has_covariance);
    Eigen::Matrix<double, 6, 1> null;
    null << 1.0, 0.0, WireSlope(flight.x0), 0.0, -1.0 / kA, 0.0;
    null.normalize();
    const double angle_deg =
        std::acos(std::min(1.0, std::abs(null.dot(r.weakest_direction)))) * 180.0 / M_PI;
    std::printf("weakest eigenvalue %.3g, direction angle to (1, 0, %.3f, 0, -1/a, 0): %.3f deg\n",
                r.weakest_eigenvalue, WireSlope(flight.x0), angle_deg);
    EXPECT_LT(angle_deg, 0.5);  // the slope alone tilts it by 5.7 deg
    EXPECT_EQ(r.status, Status::kDegraded);
}

// Nothing matched for longer than lost_after_s: kLost; the wire back: tracked again, from the
// IMU prediction alone. A frame without usable points is kLost at once, as for every method.
TEST(SecantPlusFilter, LostWhenNothingMatchesAndRecoversWhenTheWireReturns) {
    const PriorMap map = CatenaryMap();
    const Flight flight;
    const auto config = std::get<SecantPlusLocalizerConfig>(DefaultConfig("secant_plus"));
    LocalizerInit init;
    init.T_map_lidar0.translation() = flight.Position(0.0);
    init.v_map0 = {flight.speed, 0.0, 0.0};
    auto loc = MakeLocalizer(config, map, init);
    std::mt19937 rng(4);
    std::vector<Status> status;
    double err_back = 0.0;
    for (int frame = 0; frame < 80; ++frame) {  // wire, 3 s without, wire again
        const double t0 = 0.1 * frame;
        const bool gap = frame >= 20 && frame < 50;
        LidarFrame scan = WireScan(flight, t0, rng);
        if (gap) {  // points, but none near the wire (50 m down)
            for (LidarPoint& p : scan.points) p.p.z() -= 50.0f;
        }
        const FrameResult r = loc->process(scan, Imu(flight, t0, t0 + 0.1, Eigen::Vector3d::Zero(),
                                                     config.imu.gravity_mps2, config.imu, rng));
        status.push_back(r.status);
        if (frame == 79) {  // across the span: along it, one wire cannot correct the coast
            err_back = (r.T_map_lidar.translation() - flight.Position(t0)).tail<2>().norm();
        }
    }
    EXPECT_NE(status[19], Status::kLost);
    EXPECT_EQ(status[25], Status::kDegraded);  // 0.6 s without a match
    EXPECT_EQ(status[49], Status::kLost);      // 3 s
    EXPECT_NE(status[50], Status::kLost);
    EXPECT_NE(status[79], Status::kLost);
    std::printf("lateral/vertical error after the gap %.3f m\n", err_back);
    EXPECT_LT(err_back, 0.1);
    EXPECT_EQ(loc->process(LidarFrame{}, {}).status, Status::kLost);
}

}  // namespace
}  // namespace spanbench::localizer
