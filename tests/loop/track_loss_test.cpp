// Where a method first lost track (loop/track_loss.hpp): synthetic error histories whose loss
// frame, axis and cause are known by construction.
#include "spanbench/loop/track_loss.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace spanbench::loop {
namespace {

// 10 Hz frames along +x (the span), error e(t) from `error`, covariance diag(sx², sy², sz²).
template <class F>
std::vector<TrackFrame> History(int n, F error, Eigen::Vector3d sigma) {
    std::vector<TrackFrame> frames(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        TrackFrame& f = frames[static_cast<std::size_t>(k)];
        f.t = 0.1 * k;
        f.distance_m = 2.0 * f.t;
        f.error = error(f.t);
        f.zone = {worlds::Zone::Kind::kSpan, 1};
        f.has_covariance = true;
        f.covariance = sigma.cwiseAbs2().asDiagonal();
    }
    return frames;
}

TEST(TrackLoss, NoLossWhileTheErrorStaysWithinTheLimits) {
    const auto frames =
        History(300, [](double t) { return Eigen::Vector3d(0.8 * std::sin(t), 0.5, -0.9); },
                {0.5, 0.5, 0.5});
    EXPECT_FALSE(FindTrackLoss(frames, 1.0, 1.0).lost);
}

TEST(TrackLoss, ABriefExcursionIsNotALoss) {
    // 3 s beyond the limit, then back: shorter than the 5 s hold.
    const auto frames =
        History(300, [](double t) { return Eigen::Vector3d(t > 10 && t < 13 ? 4.0 : 0.1, 0, 0); },
                {0.1, 0.1, 0.1});
    EXPECT_FALSE(FindTrackLoss(frames, 1.0, 1.0).lost);
}

TEST(TrackLoss, AnAlongSpanSlipTheCovarianceSawIsDegeneracy) {
    // The error grows along the span from t = 12 s; the covariance is long along the span.
    const auto frames = History(
        300, [](double t) { return Eigen::Vector3d(t > 12.05 ? 0.5 * (t - 10) : 0.2, 0.1, 0); },
        {3.0, 0.1, 0.1});
    const TrackLoss l = FindTrackLoss(frames, 1.0, 1.0);
    ASSERT_TRUE(l.lost);
    EXPECT_EQ(l.frame, 121);  // the first frame beyond 1 m: 0.5 (12.1 - 10) m
    EXPECT_NEAR(l.t, 12.1, 1e-9);
    EXPECT_NEAR(l.distance_m, 24.2, 1e-9);
    EXPECT_EQ(ZoneName(l.zone), "S1");
    EXPECT_EQ(l.axis, "along");
    EXPECT_EQ(l.status, "ok");
    EXPECT_EQ(l.cause, "along-span degeneracy");
    EXPECT_NEAR(l.sigma_ratio, 1.05 / 3.0, 0.01);
}

TEST(TrackLoss, AVerticalDriftBeyondFiveSigmaSaidOkIsConfidentlyWrong) {
    const auto frames =
        History(200, [](double t) { return Eigen::Vector3d(0.1, 0, 0.2 * t); }, {0.1, 0.1, 0.1});
    const TrackLoss l = FindTrackLoss(frames, 1.0, 1.0);
    ASSERT_TRUE(l.lost);
    EXPECT_EQ(l.axis, "vertical");
    EXPECT_EQ(l.cause, "vertical drift (confidently wrong)");
    EXPECT_GT(l.sigma_ratio, 5.0);
}

TEST(TrackLoss, TheMethodsOwnLostAndDegradedStatusAreReported) {
    auto frames =
        History(200, [](double t) { return Eigen::Vector3d(0, t > 5 ? 8.0 : 0, 0); }, {1, 1, 1});
    for (TrackFrame& f : frames) f.lost = f.t > 5;
    TrackLoss l = FindTrackLoss(frames, 1.0, 1.0);
    ASSERT_TRUE(l.lost);
    EXPECT_EQ(l.status, "lost");
    EXPECT_EQ(l.cause, "no fit");
    for (TrackFrame& f : frames) f.lost = false, f.degraded = true;
    l = FindTrackLoss(frames, 1.0, 1.0);
    EXPECT_EQ(l.status, "degraded");
    EXPECT_EQ(l.axis, "lateral");
    EXPECT_EQ(l.cause, "lateral drift");  // degraded: it said so, not confidently wrong
}

TEST(TrackLoss, ALossInTheLastSecondsStillCounts) {
    // Beyond the limit for the last 2 s only: the flight ended before the hold did.
    const auto frames = History(
        100, [](double t) { return Eigen::Vector3d(t >= 7.95 ? 3.0 : 0, 0, 0); },
        Eigen::Vector3d::Ones());
    const TrackLoss l = FindTrackLoss(frames, 1.0, 1.0);
    ASSERT_TRUE(l.lost);
    EXPECT_EQ(l.frame, 80);
}

}  // namespace
}  // namespace spanbench::loop
