// Jacobians of secant_plus against central differences: the propagation's error transition
// (Sola 2017 eq. (269)), the wire point-to-curve and the tower point-to-plane residuals.
#include <gtest/gtest.h>

#include <random>

#include "eskf.hpp"
#include "wire_residuals.hpp"

namespace spanbench::localizer {
namespace {

NominalState RandomState(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    const auto v = [&](double s) -> Eigen::Vector3d {
        return Eigen::Vector3d(n(rng), n(rng), n(rng)) * s;
    };
    NominalState x;
    x.p = v(10.0);
    x.v = v(5.0);
    x.R = ExpSO3(v(1.0));
    x.ba = v(0.05);
    x.bg = v(0.01);
    return x;
}

TEST(EskfPropagation, ErrorTransitionMatchesNumericDifferentiation) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 5; ++trial) {
        const NominalState x = RandomState(rng);
        const Eigen::Vector3d gyro(0.3, -0.2, 0.5), accel(0.8, -0.4, 9.9), g(0, 0, -9.80665);
        const double dt = 0.05, h = 1e-6;
        const Matrix15d F = ErrorTransition(x, gyro, accel, dt);
        const NominalState y = IntegrateNominal(x, gyro, accel, g, dt);
        Matrix15d Fn;
        for (int j = 0; j < 15; ++j) {
            Vector15d d = Vector15d::Zero();
            d(j) = h;
            const Vector15d plus = y.Minus(IntegrateNominal(x.Plus(d), gyro, accel, g, dt));
            const Vector15d minus = y.Minus(IntegrateNominal(x.Plus(-d), gyro, accel, g, dt));
            Fn.col(j) = (plus - minus) / (2.0 * h);
        }
        EXPECT_LT((F - Fn).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial << "\n" << F - Fn;
    }
}

TEST(EskfPropagation, CovarianceOfAStaticImuGrowsAsTheDensities) {
    EskfNoiseConfig noise;
    NominalState x0;
    Eskf f(noise, x0, 0.0);
    ImuSample s;
    s.accel = {0.0, 0.0, noise.gravity_mps2};
    const Matrix15d P0 = f.P();
    for (int k = 1; k <= 200; ++k) f.Propagate(s, k * 0.005);
    // Velocity: sigma_v^2 + sigma_ba^2 t^2 + density^2 t (+ random walk, small) at t = 1 s.
    const double t = 1.0;
    const double expected = P0(eskf::kV + 2, eskf::kV + 2) +
                            std::pow(noise.accel_bias_sigma_mps2 * t, 2) +
                            std::pow(noise.accelerometer_noise_density, 2) * t +
                            std::pow(noise.accelerometer_random_walk, 2) * t * t * t / 3.0;
    EXPECT_NEAR(f.P()(eskf::kV + 2, eskf::kV + 2), expected, 1e-3 * expected);
    EXPECT_NEAR(f.x().p.norm(), 0.0, 1e-9);  // at rest, gravity cancelled
}

// Consider parameters at constant velocity: the position error's cross-covariance with them
// moves as F C (dp gains dv dt each step: C_p(t) = C_p(0) + t C_v(0)) and decays as
// exp(-distance / length) (first-order Gauss-Markov in distance).
TEST(EskfPropagation, ConsiderCrossCovarianceFollowsTheTransitionAndDecaysWithDistance) {
    EskfNoiseConfig noise;
    NominalState x0;
    x0.v = {5.0, 0.0, 0.0};
    Eskf f(noise, x0, 0.0, 3, 20.0);
    Matrix15Xd C = Matrix15Xd::Zero(15, 3);
    C.block<3, 3>(eskf::kP, 0) = Eigen::Matrix3d::Identity() * 1e-3;
    C.block<3, 3>(eskf::kV, 0) = Eigen::Matrix3d::Identity() * 1e-4;
    f.Set(x0, f.P(), C);
    ImuSample s;
    s.accel = {0.0, 0.0, noise.gravity_mps2};
    for (int k = 1; k <= 200; ++k) f.Propagate(s, k * 0.005);  // 1 s, 5 m
    const double decay = std::exp(-5.0 / 20.0);
    EXPECT_NEAR(f.C()(eskf::kP, 0), decay * (1e-3 + 1.0 * 1e-4), 1e-9);
    EXPECT_NEAR(f.C()(eskf::kV + 1, 1), decay * 1e-4, 1e-10);
    EXPECT_NEAR(f.C()(eskf::kP, 1), 0.0, 1e-12);
}

// A wire along a catenary z = z0 + a (cosh(y'/a) - 1), stored as a cubic in u.
WireModel CubicWire(double yaw) {
    WireModel w;
    w.coefficients = {30.0, 1.5, 12.0, 0.8};
    w.curve_a = {-200.0f, 0.0f};
    w.curve_b = {200.0f, 0.0f};
    const Eigen::Vector2d a = RotateFromWirePlane(yaw, {5.0, -200.0});
    const Eigen::Vector2d b = RotateFromWirePlane(yaw, {5.0, 200.0});
    w.end_a = Eigen::Vector3f(float(a.x()), float(a.y()), 40.0f);
    w.end_b = Eigen::Vector3f(float(b.x()), float(b.y()), 40.0f);
    return w;
}

// A point within the curve's usable stretch, about 1 m beside and 2 m above or below it.
Eigen::Vector3d PointNear(const WireCurve& wire, std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double y = 150.0 * (2.0 * std::uniform_real_distribution<double>(0, 1)(rng) - 1);
    const Eigen::Vector2d xy = RotateFromWirePlane(wire.yaw(), {wire.lateral() + n(rng), y});
    double f, df, ddf;
    wire.Evaluate(y, &f, &df, &ddf);
    return {xy.x(), xy.y(), f + 2.0 * n(rng)};
}

TEST(SecantPlusResiduals, PointToCurveJacobianMatchesNumericDifferentiation) {
    const WireCurve wire(CubicWire(0.7));
    std::mt19937 rng(5);
    int tested = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Vector3d p = PointNear(wire, rng);
        CurveResidual r;
        ASSERT_TRUE(PointToCurve(wire, p, 10.0, &r));
        Eigen::Matrix<double, 2, 3> Jn;
        for (int j = 0; j < 3; ++j) {
            const double h = 1e-5;
            CurveResidual a, b;
            ASSERT_TRUE(PointToCurve(wire, p + h * Eigen::Vector3d::Unit(j), 10.0, &a));
            ASSERT_TRUE(PointToCurve(wire, p - h * Eigen::Vector3d::Unit(j), 10.0, &b));
            Jn.col(j) = (a.r - b.r) / (2 * h);
        }
        EXPECT_LT((r.J - Jn).cwiseAbs().maxCoeff(), 1e-7) << r.J << "\n" << Jn;
        // Through the pose: p = p_imu + R Exp(dtheta) p_body.
        const Eigen::Matrix3d R = ExpSO3(Eigen::Vector3d(0.1, -0.2, 0.9));
        const Eigen::Vector3d p_body(12.0, -3.0, 6.0);
        const Eigen::Vector3d p_imu = p - R * p_body;
        const Eigen::Matrix<double, 2, 6> H = r.J * PointPoseJacobian(R, p_body);
        Eigen::Matrix<double, 2, 6> Hn;
        for (int j = 0; j < 6; ++j) {
            const double h = 1e-6;
            Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
            d(j) = h;
            const auto at = [&](const Eigen::Matrix<double, 6, 1>& e) {
                CurveResidual c;
                PointToCurve(wire, p_imu + e.head<3>() + R * ExpSO3(e.tail<3>()) * p_body, 10.0,
                             &c);
                return c.r;
            };
            Hn.col(j) = (at(d) - at(-d)) / (2 * h);
        }
        EXPECT_LT((H - Hn).cwiseAbs().maxCoeff(), 1e-6) << H << "\n" << Hn;
        ++tested;
    }
    EXPECT_EQ(tested, 20);
}

// The curve moved by a shape (a swing and a sag change): dr/dp and dr/d(shape) against central
// differences, and the shape's displacement is g = 1 - u^2: zero at the ends, full at mid-curve.
TEST(SecantPlusResiduals, ShapedCurveJacobiansMatchNumericDifferentiation) {
    const WireCurve wire(CubicWire(0.7));
    const WireShape shape(0.6, -0.8);
    std::mt19937 rng(9);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Vector3d p = PointNear(wire, rng);
        CurveResidual r;
        ASSERT_TRUE(PointToCurve(wire, p, 10.0, shape, &r));
        Eigen::Matrix<double, 2, 3> Jn;
        Eigen::Matrix2d Nn;
        const double h = 1e-5;
        for (int j = 0; j < 3; ++j) {
            CurveResidual a, b;
            ASSERT_TRUE(PointToCurve(wire, p + h * Eigen::Vector3d::Unit(j), 10.0, shape, &a));
            ASSERT_TRUE(PointToCurve(wire, p - h * Eigen::Vector3d::Unit(j), 10.0, shape, &b));
            Jn.col(j) = (a.r - b.r) / (2 * h);
        }
        for (int j = 0; j < 2; ++j) {
            CurveResidual a, b;
            ASSERT_TRUE(PointToCurve(wire, p, 10.0, shape + h * Eigen::Vector2d::Unit(j), &a));
            ASSERT_TRUE(PointToCurve(wire, p, 10.0, shape - h * Eigen::Vector2d::Unit(j), &b));
            Nn.col(j) = (a.r - b.r) / (2 * h);
        }
        EXPECT_LT((r.J - Jn).cwiseAbs().maxCoeff(), 1e-7) << r.J << "\n" << Jn;
        EXPECT_LT((r.N - Nn).cwiseAbs().maxCoeff(), 1e-7) << r.N << "\n" << Nn;
    }
    // On the moved curve the residual vanishes; the move is full at mid-curve, 0 at the ends.
    const double mid = 0.5 * (wire.y_begin() + wire.y_end());
    for (const double y : {mid, wire.y_begin() + 20.0}) {
        double f, df, ddf, dg;
        wire.Evaluate(y, &f, &df, &ddf);
        const double g = wire.Bump(y, &dg);
        const Eigen::Vector2d xy =
            RotateFromWirePlane(wire.yaw(), {wire.lateral() + shape.x() * g, y});
        CurveResidual r;
        ASSERT_TRUE(PointToCurve(wire, {xy.x(), xy.y(), f + shape.y() * g}, 10.0, shape, &r));
        EXPECT_LT(r.r.norm(), 1e-9);
    }
    double dg;
    EXPECT_DOUBLE_EQ(wire.Bump(mid, &dg), 1.0);
    EXPECT_NEAR(wire.Bump(wire.y_begin(), &dg), 0.0, 1e-12);
    EXPECT_NEAR(wire.Bump(wire.y_end(), &dg), 0.0, 1e-12);
}

TEST(SecantPlusResiduals, PointToCurveIsThePerpendicularDistanceAndSkipsTheEnds) {
    const WireCurve wire(CubicWire(-0.3));
    double f, df, ddf;
    const double y = 60.0;
    wire.Evaluate(y, &f, &df, &ddf);
    // A point 0.5 m off the curve along its normal in the vertical plane.
    const Eigen::Vector2d normal = Eigen::Vector2d(-df, 1.0).normalized();  // (y', z)
    const double yq = y + 0.5 * normal.x();
    const Eigen::Vector2d xy = RotateFromWirePlane(wire.yaw(), {wire.lateral() + 0.2, yq});
    CurveResidual r;
    ASSERT_TRUE(PointToCurve(wire, {xy.x(), xy.y(), f + 0.5 * normal.y()}, 10.0, &r));
    EXPECT_NEAR(r.r.x(), 0.2, 1e-9);
    EXPECT_NEAR(r.r.y(), 0.5, 2e-3);  // curvature: second order
    const Eigen::Vector2d end = RotateFromWirePlane(wire.yaw(), {wire.lateral(), 195.0});
    EXPECT_FALSE(PointToCurve(wire, {end.x(), end.y(), 40.0}, 10.0, &r));
}

TEST(SecantPlusResiduals, PointToPlaneJacobianMatchesNumericDifferentiation) {
    // A tilted planar patch of map points (a tower face), 0.1 m grid.
    const Eigen::Vector3d n0 = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const Eigen::Vector3d u = n0.cross(Eigen::Vector3d::UnitX()).normalized(), v = n0.cross(u);
    std::vector<Eigen::Vector3f> pts;
    for (int i = -20; i <= 20; ++i)
        for (int j = -20; j <= 20; ++j) pts.push_back((0.1 * (i * u + j * v)).cast<float>());
    const TowerPlanes planes(pts, 1.0, 6, 0.1);
    const Eigen::Matrix3d R = ExpSO3(Eigen::Vector3d(-0.2, 0.3, 1.2));
    const Eigen::Vector3d p_body(-4.0, 7.0, 2.0);
    const Eigen::Vector3d p_w = 0.3 * u - 0.2 * v + 0.15 * n0;
    const Eigen::Vector3d p_imu = p_w - R * p_body;
    LocalPlane pl;
    ASSERT_TRUE(planes.PlaneAt(p_w, &pl));
    EXPECT_NEAR(std::abs(pl.n.dot(n0)), 1.0, 1e-9);
    const auto residual = [&](const Eigen::Matrix<double, 6, 1>& e) {
        return pl.n.dot(p_imu + e.head<3>() + R * ExpSO3(e.tail<3>()) * p_body - pl.c);
    };
    EXPECT_NEAR(std::abs(residual(Eigen::Matrix<double, 6, 1>::Zero())), 0.15, 1e-6);
    const Eigen::Matrix<double, 1, 6> H = pl.n.transpose() * PointPoseJacobian(R, p_body);
    for (int j = 0; j < 6; ++j) {
        Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
        d(j) = 1e-6;
        EXPECT_NEAR(H(j), (residual(d) - residual(-d)) / 2e-6, 1e-6) << j;
    }
    // A line of points (a wire-like edge) is not a plane.
    std::vector<Eigen::Vector3f> line;
    for (int i = -20; i <= 20; ++i) line.push_back(Eigen::Vector3f(0.05f * i, 0.0f, 0.0f));
    EXPECT_FALSE(TowerPlanes(line, 1.0, 6, 0.1).PlaneAt(Eigen::Vector3d::Zero(), &pl));
}

}  // namespace
}  // namespace spanbench::localizer
