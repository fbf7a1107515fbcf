// Sec. III-B reconstruction: degree selection, catenary accuracy, bridging, storage size.
#include "spanbench/localizer/wire_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "spanbench/worlds/random.hpp"

namespace spanbench::localizer {
namespace {

// A level 400 m span with a = 1787 m (240/40 conductor at 20 % RTS, docs/physical-defaults.md),
// running along direction `yaw` from (x0, y0); s in [0, 400].
struct Catenary {
    double a = 1787.0, span = 400.0, yaw = 0.6, x0 = 120.0, y0 = -40.0, c = 30.0;
    double Z(double s) const { return a * std::cosh((s - span / 2) / a) - a + c; }
    Eigen::Vector3d P(double s, double lateral = 0.0) const {
        const Eigen::Vector2d d(std::sin(yaw), std::cos(yaw)), n(std::cos(yaw), -std::sin(yaw));
        const Eigen::Vector2d xy = Eigen::Vector2d(x0, y0) + s * d + lateral * n;
        return {xy.x(), xy.y(), Z(s)};
    }
};

std::vector<Eigen::Vector3d> Sample(const Catenary& w, int n, double sigma, double gap_lo = 0,
                                    double gap_hi = 0) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < n; ++i) {
        const double s = w.span * i / (n - 1);
        if (s > gap_lo && s < gap_hi) continue;
        random::Stream rng(random::Key(11, i));
        pts.push_back(w.P(s) + sigma * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()));
    }
    return pts;
}

// Max |z_fit - z_true| over s in [lo, hi], evaluated at the true catenary's points.
double MaxError(const WireModel& m, const Catenary& w, double lo, double hi) {
    double e = 0;
    for (double s = lo; s <= hi; s += 0.5) {
        const Eigen::Vector3d p = w.P(s);
        const double y = RotateToWirePlane(m.yaw(), p.head<2>()).y();
        e = std::max(e, std::abs(m.Height(y) - p.z()));
    }
    return e;
}

TEST(WireFit, ParabolaGivesDegreeTwo) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= 200; ++i) {
        const double y = -100.0 + i;
        pts.emplace_back(5.0, y, 20.0 + 0.002 * y * y - 0.01 * y);
    }
    WireFitConfig c;
    c.error_threshold_m = 0.001;
    const WireFitResult r = FitWire(pts, c);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.model.degree(), 2);
    EXPECT_LT(r.model.fit_error_m, 1e-6);
    EXPECT_GT(r.errors_per_degree[1], 1.0);  // a line cannot follow 20 m of sag
    EXPECT_NEAR(r.model.yaw(), 0.0, 1e-9);
    EXPECT_EQ(r.model.bytes(), 64);
}

TEST(WireFit, CatenaryWithinThresholdAtStatedDegree) {
    // Sec. III-B's E_T = 0.001 m on the RMS deviation S: a parabola is within ~1 mm RMS of a
    // 400 m catenary (at most s r^2 / 3 = 2.9 mm anywhere), so degree 2 is the first under E_T.
    const Catenary w;
    const double sag = w.Z(0) - w.Z(w.span / 2), r = sag / w.span;
    WireFitConfig c;
    c.error_threshold_m = 0.001;
    const WireFitResult r2 = FitWire(Sample(w, 801, 0.0), c);
    ASSERT_TRUE(r2.ok);
    EXPECT_EQ(r2.model.degree(), 2);
    EXPECT_LT(r2.model.fit_error_m, c.error_threshold_m);
    EXPECT_LT(MaxError(r2.model, w, 0, w.span), sag * r * r / 3);
    EXPECT_NEAR(r2.model.yaw(), w.yaw, 1e-6);
    // E_T = 0.1 mm: the span is even about mid-span, so degree 3 gains nothing; degree 4.
    c.error_threshold_m = 1e-4;
    const WireFitResult r4 = FitWire(Sample(w, 801, 0.0), c);
    ASSERT_TRUE(r4.ok);
    EXPECT_EQ(r4.model.degree(), 4);
    EXPECT_LT(r4.model.fit_error_m, c.error_threshold_m);
    EXPECT_LT(MaxError(r4.model, w, 0, w.span), 3 * c.error_threshold_m);
    EXPECT_EQ(r4.model.bytes(), 80);
}

TEST(WireFit, NoisyCatenaryAtSectionVThreshold) {
    // Sec. V: E_T = 0.1 m; 3 cm range noise (VLP-16). A parabola is the first fit under E_T.
    const Catenary w;
    const WireFitResult r = FitWire(Sample(w, 2000, 0.03), WireFitConfig{});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.model.degree(), 2);
    EXPECT_LT(r.model.fit_error_m, 0.1);
    EXPECT_LT(MaxError(r.model, w, 0, w.span), 0.03);
    EXPECT_EQ(r.model.bytes(), 64);
}

TEST(WireFit, BridgesRemovedThirtyPercentSection) {
    // 30 % of the span removed (s in (150, 270)); the curve must fill it within the error the
    // fit reports for the points it saw.
    const Catenary w;
    const WireFitResult r = FitWire(Sample(w, 2000, 0.03, 150.0, 270.0), WireFitConfig{});
    ASSERT_TRUE(r.ok);
    const double bridged = MaxError(r.model, w, 150.0, 270.0);
    RecordProperty("bridged_max_error_m", std::to_string(bridged));
    EXPECT_LT(bridged, r.model.fit_error_m);
    // And noise-free at E_T = 0.1 mm (degree 4).
    WireFitConfig fine;
    fine.error_threshold_m = 1e-4;
    const WireFitResult f = FitWire(Sample(w, 801, 0.0, 150.0, 270.0), fine);
    ASSERT_TRUE(f.ok);
    EXPECT_EQ(f.model.degree(), 4);
    EXPECT_LT(MaxError(f.model, w, 150.0, 270.0), 3 * fine.error_threshold_m);
}

TEST(WireFit, BytesPerWireAtMost120) {
    const Catenary w;
    WireFitConfig c;
    c.error_threshold_m = 1e-12;  // with no convergence stop: the highest degree
    c.min_relative_gain = 0.0;
    const WireFitResult r = FitWire(Sample(w, 801, 0.0), c);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.model.degree(), 9);
    EXPECT_EQ(r.model.bytes(), 120);
}

TEST(WireFit, TooFewPointsIsNotOk) {
    const WireFitResult r = FitWire({{0, 0, 0}, {1, 1, 1}}, WireFitConfig{});
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.message.empty());
}

}  // namespace
}  // namespace spanbench::localizer
