// Secant-slope matching (Sec. IV) on analytic wires built in code.
#include "spanbench/localizer/secant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "spanbench/localizer/wire_fit.hpp"
#include "spanbench/worlds/random.hpp"

namespace spanbench::localizer {
namespace {

// A 400 m catenary (a = 1787 m, sag ≈ 11.2 m) from (0, 0, 60) heading 30° north of east.
struct TrueWire {
    double a = 1787.0, L = 400.0, heading = 30.0 * M_PI / 180.0;
    Eigen::Vector3d p0{0.0, 0.0, 60.0};
    double Z(double s) const {
        return p0.z() + a * (std::cosh((s - L / 2) / a) - std::cosh(L / 2 / a));
    }
    Eigen::Vector3d Point(double s, double lateral = 0.0) const {
        const Eigen::Vector2d u(std::cos(heading), std::sin(heading)), n(-u.y(), u.x());
        const Eigen::Vector2d xy = p0.head<2>() + s * u + lateral * n;
        return {xy.x(), xy.y(), Z(s)};
    }
};

WireModel FitTrueWire(const TrueWire& w) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= 800; ++i) pts.push_back(w.Point(w.L * i / 800));
    WireFitConfig cfg;
    cfg.error_threshold_m = 0.001;
    const WireFitResult fit = FitWire(pts, cfg);
    EXPECT_TRUE(fit.ok) << fit.message;
    return fit.model;
}

// Plane abscissa y' of a true along-span position s (the fitted model starts at s = 0).
double PlaneY(const WireModel& m, const TrueWire& w, double s) {
    return RotateToWirePlane(m.yaw(), w.Point(s).head<2>()).y();
}

TEST(Secant, SlopeAndLengthFollowEq9) {
    const Secant s = MakeSecant({50.0, 10.0}, {10.0, 12.0});
    EXPECT_DOUBLE_EQ(s.d, 40.0);
    EXPECT_DOUBLE_EQ(s.k, -2.0 / 40.0);
    EXPECT_NEAR(SecantError(0.1, 0.1), 0.0, 1e-15);
    EXPECT_NEAR(SecantError(1.0, 0.0), M_PI / 4, 1e-12);  // Eq. (11): angle between secants
}

TEST(Secant, BisectionFindsTheTrueSecantOnACatenary) {
    const TrueWire w;
    const WireModel m = FitTrueWire(w);
    SecantConfig cfg;
    for (double s : {10.0, 80.0, 150.0, 240.0}) {
        const double d = 100.0;
        const Eigen::Vector2d a(PlaneY(m, w, s), w.Z(s)), b(PlaneY(m, w, s + d), w.Z(s + d));
        const SecantMatch match = MatchSecant(m, MakeSecant(a, b), cfg);
        ASSERT_TRUE(match.ok) << match.why;
        // 1 µrad of slope is ≈ a·δk ≈ 2 mm along the span; the fit adds ≤ 1 mm of height error.
        EXPECT_NEAR(match.e0.x(), a.x(), 0.05) << "s = " << s;
        EXPECT_NEAR(match.e1.x() - match.e0.x(), d, 1e-9);
        EXPECT_NEAR(match.e0.y(), a.y(), 0.005);
        EXPECT_LT(match.iterations, cfg.max_iterations);
    }
}

TEST(Secant, SlopeOutsideTheEndSecantsFails) {
    const TrueWire w;
    const WireModel m = FitTrueWire(w);
    const Secant steep = MakeSecant({10.0, 0.0}, {110.0, 30.0});  // k = 0.3: no such secant
    const SecantMatch match = MatchSecant(m, steep, SecantConfig{});
    EXPECT_FALSE(match.ok);
    EXPECT_NE(match.why.find("k_AA'"), std::string::npos);
    const Secant too_long = MakeSecant({0.0, 0.0}, {500.0, 0.0});
    EXPECT_FALSE(MatchSecant(m, too_long, SecantConfig{}).ok);
}

TEST(Secant, ExtractionKeepsTheLongestLineAndAveragesEndNeighbours) {
    // Two ring crossings 60 m apart plus an isolated return 200 m further on.
    std::vector<Eigen::Vector3d> q;
    for (int i = 0; i < 5; ++i) q.emplace_back(0.0, 100.0 + 0.2 * i, 50.0);
    for (int i = 0; i < 5; ++i) q.emplace_back(0.0, 150.0 + 0.2 * i, 51.0);
    q.emplace_back(0.0, 350.0, 55.0);
    SecantConfig cfg;
    const std::optional<Secant> s = ExtractSecant(q, cfg);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->t0.x(), 100.4, 1e-9);  // centroid of the first crossing
    EXPECT_NEAR(s->t1.x(), 150.4, 1e-9);
    EXPECT_NEAR(s->k, 1.0 / 50.0, 1e-9);
    cfg.min_length_m = 60.0;
    EXPECT_FALSE(ExtractSecant(q, cfg));
}

// The scan sees the wire at three ring crossings; the predicted pose is off by a known
// translation and yaw. The correction must undo both; with range noise the along-wire part is
// limited by a·δk (the slope's noise times the catenary parameter).
class SecantCorrectionTest : public ::testing::TestWithParam<double> {};

TEST_P(SecantCorrectionTest, RecoversAKnownPoseOffset) {
    const double noise_m = GetParam();
    const TrueWire w;
    PriorMap map;
    map.wires.push_back(FitTrueWire(w));
    const Eigen::Vector3d sensor = w.Point(150.0, -15.0) - Eigen::Vector3d(0, 0, 5.0);
    random::Stream rng(random::Key(42));
    std::vector<Eigen::Vector3d> truth;
    for (double s0 : {95.0, 140.0, 205.0}) {
        for (int i = 0; i < 6; ++i) {
            truth.push_back(w.Point(s0 + 0.3 * i) +
                            noise_m * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()));
        }
    }
    const double yaw_err = 0.4 * M_PI / 180.0;
    const Eigen::Vector3d t_err(1.5, -1.0, 0.3);  // 1.6 m across the wire, 2.1 m along
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_err, Eigen::Vector3d::UnitZ()).matrix();
    std::vector<Eigen::Vector3d> predicted;  // T_pred = T_err * T_true about the sensor
    for (const auto& p : truth) predicted.push_back(sensor + t_err + R * (p - sensor));
    SecantConfig cfg;
    cfg.propagation_distance_m = 80.0;  // the crossings are 45 and 65 m apart
    const SecantCorrection c = EstimateSecantCorrection(map, predicted, sensor + t_err, cfg);
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.wires_matched, 1);
    EXPECT_NEAR(c.yaw_rad, -yaw_err, 0.05 * M_PI / 180.0);
    // δk ≈ √2·σ/√6 / 110 m; along error ≈ a·δk (≈ 0.1 m at 1 cm noise), plus up to 5 cm from
    // the 1 mm fit (E_T) and the yaw estimate.
    const double along_bound = 0.05 + 3.0 * w.a * std::sqrt(2.0 / 6.0) * noise_m / 110.0;
    EXPECT_NEAR((c.translation + t_err).norm(), 0.0, along_bound) << c.translation.transpose();
}

INSTANTIATE_TEST_SUITE_P(Noise, SecantCorrectionTest, ::testing::Values(0.0, 0.01));

// A pitch error reads as a large along-span shift (a·δθ); it must not veto the lateral and
// vertical corrections, which the along-span gate does not concern.
TEST(SecantGate, LateralCorrectionAcceptedDespiteALargeAlongSpanPart) {
    const TrueWire w;
    PriorMap map;
    map.wires.push_back(FitTrueWire(w));
    const Eigen::Vector3d sensor = w.Point(150.0, -15.0) - Eigen::Vector3d(0, 0, 5.0);
    const Eigen::Vector3d u(std::cos(w.heading), std::sin(w.heading), 0.0);
    const Eigen::Vector3d n(-u.y(), u.x(), 0.0);
    const Eigen::Vector3d across = 1.0 * n + 0.3 * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d t_err = 6.0 * u + across;  // 6 m along: beyond the 3 m gate
    std::vector<Eigen::Vector3d> predicted;
    for (double s0 : {95.0, 140.0, 205.0})
        for (int i = 0; i < 6; ++i) predicted.push_back(w.Point(s0 + 0.3 * i) + t_err);
    SecantConfig cfg;
    cfg.propagation_distance_m = 80.0;
    const SecantCorrection c = EstimateSecantCorrection(map, predicted, sensor + t_err, cfg);
    ASSERT_TRUE(c.ok);
    EXPECT_NEAR((c.translation + across).norm(), 0.0, 0.02) << c.translation.transpose();
}

// A twin bundle, 0.4 m apart side by side; the map wire is fitted to one sub-conductor. Each
// map wire takes its own conductor's points: averaging the two put the pose 0.2 m off.
TEST(SecantBundle, EachMapWireTakesItsOwnSubConductor) {
    const TrueWire w;
    PriorMap map;
    map.wires.push_back(FitTrueWire(w));
    const Eigen::Vector3d sensor = w.Point(150.0, -15.0) - Eigen::Vector3d(0, 0, 5.0);
    const Eigen::Vector3d n(-std::sin(w.heading), std::cos(w.heading), 0.0);
    const Eigen::Vector3d t_err = 0.1 * n + Eigen::Vector3d(0.5, 0.5, 0.1);
    std::vector<Eigen::Vector3d> predicted;
    for (double s0 : {95.0, 140.0, 205.0}) {
        for (int i = 0; i < 6; ++i) {
            for (double lateral : {0.0, 0.4}) {
                predicted.push_back(w.Point(s0 + 0.3 * i, lateral) + t_err);
            }
        }
    }
    SecantConfig cfg;
    cfg.propagation_distance_m = 80.0;
    const SecantCorrection c = EstimateSecantCorrection(map, predicted, sensor + t_err, cfg);
    ASSERT_TRUE(c.ok);
    EXPECT_NEAR(n.dot(c.translation + t_err), 0.0, 0.02) << c.translation.transpose();
    EXPECT_NEAR((c.translation + t_err).norm(), 0.0, 0.05) << c.translation.transpose();
}

TEST(Secant, NoWireNoCorrection) {
    const TrueWire w;
    PriorMap map;
    map.wires.push_back(FitTrueWire(w));
    const std::vector<Eigen::Vector3d> ground = {{10, 10, 0}, {20, 10, 0}, {30, 12, 0}};
    EXPECT_FALSE(EstimateSecantCorrection(map, ground, {0, 0, 50}, SecantConfig{}).ok);
    EXPECT_FALSE(EstimateSecantCorrection(map, {}, {0, 0, 50}, SecantConfig{}).ok);
}

}  // namespace
}  // namespace spanbench::localizer
