#include "spanbench/worlds/catenary.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spanbench::worlds {
namespace {

constexpr double kMm = 1e-3;

TEST(Catenary, LevelSpanSagMatchesClosedForm) {
    // docs/physical-defaults.md: 240/40 on 400 m with a ≈ 1787 m sags ≈ 11.2 m.
    const double a = 1787.0, L = 400.0;
    const Catenary c({0, 0, 50}, {L, 0, 50}, a);
    EXPECT_NEAR(c.s0(), L / 2, kMm);
    EXPECT_NEAR(c.Sag(), a * (std::cosh(L / (2 * a)) - 1), kMm);
    EXPECT_NEAR(c.Sag(), 11.2, 0.05);
    EXPECT_NEAR(c.Z(0), 50.0, kMm);
    EXPECT_NEAR(c.Z(L), 50.0, kMm);
    EXPECT_NEAR(c.ArcLength(0, L), 2 * a * std::sinh(L / (2 * a)), kMm);
}

TEST(Catenary, InclinedSpanPassesThroughBothSupports) {
    const Eigen::Vector3d p0(10, -5, 130), p1(310, 395, 155);  // 500 m, 25 m rise
    const double a = 1640.0;
    const Catenary c(p0, p1, a);
    EXPECT_NEAR((c.Point(0) - p0).norm(), 0.0, kMm);
    EXPECT_NEAR((c.Point(c.length()) - p1).norm(), 0.0, kMm);
    EXPECT_NEAR(c.length(), 500.0, 1e-9);
    // Arc length equals the numerical integral of sqrt(1 + z'^2).
    double arc = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double s = c.length() * (i + 0.5) / n;
        arc += std::sqrt(1 + c.Slope(s) * c.Slope(s)) * c.length() / n;
    }
    EXPECT_NEAR(c.ArcLength(0, c.length()), arc, kMm);
    // Sag of an inclined span: chord-to-curve maximum, found by dense sampling.
    double sag = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double s = c.length() * i / n;
        sag = std::max(sag, p0.z() + (p1.z() - p0.z()) * s / c.length() - c.Z(s));
    }
    EXPECT_NEAR(c.Sag(), sag, kMm);
    // The slope is monotonic (the secant method relies on it).
    for (int i = 1; i <= 100; ++i) EXPECT_GT(c.Slope(5.0 * i), c.Slope(5.0 * (i - 1)));
}

TEST(Catenary, ParameterFromSagRatioAndTension) {
    const double a = Catenary::ParameterFromSagRatio(400.0, 0.028);
    EXPECT_NEAR(a * (std::cosh(200.0 / a) - 1.0), 0.028 * 400.0, 1e-9);
    // a = H / (m g): 17.3 kN on 0.987 kg/m gives ≈ 1787 m.
    EXPECT_NEAR(Catenary::ParameterFromTension(17300.0, 0.987), 1787.3, 0.5);
}

TEST(Catenary, ParabolaDeviationMatchesSeriesEstimate) {
    // Parabola through both supports and the low point deviates by ≈ s·r²/3 (r = sag/span).
    const double L = 450.0, a = 1640.0;
    const Catenary c({0, 0, 0}, {L, 0, 0}, a);
    const double sag = c.Sag(), r = sag / L;
    double worst = 0.0;
    for (int i = 0; i <= 4500; ++i) {
        const double s = L * i / 4500;
        const double parabola = c.Z(L / 2) + 4 * sag * (s - L / 2) * (s - L / 2) / (L * L);
        worst = std::max(worst, std::abs(parabola - c.Z(s)));
    }
    const double series = sag * r * r / 3.0;
    EXPECT_GT(series, 1e-3);  // a few mm: measurable, not zero
    EXPECT_NEAR(worst, series, 0.03 * series);
}

TEST(Catenary, DistanceToCurve) {
    const Catenary c({0, 0, 40}, {400, 0, 45}, 1500.0);
    const Eigen::Vector3d on = c.Point(123.0);
    EXPECT_NEAR(c.Distance(on), 0.0, 1e-9);
    EXPECT_NEAR(c.Distance(on + Eigen::Vector3d(0, 2.5, 0)), 2.5, 1e-9);
    const Eigen::Vector3d n = Eigen::Vector3d(-c.Slope(123.0), 0, 1).normalized();
    EXPECT_NEAR(c.Distance(on + 0.7 * n), 0.7, 1e-6);
}

}  // namespace
}  // namespace spanbench::worlds
