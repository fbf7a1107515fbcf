#include "spanbench/sim/scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spanbench::sim {
namespace {

// Ground truth: 201 poses along +x at 1 m/s, 10 Hz, yawing slowly.
std::vector<io::StampedPose> Line() {
    std::vector<io::StampedPose> gt;
    for (int i = 0; i <= 200; ++i) {
        io::StampedPose p;
        p.t = 100.0 + 0.1 * i;
        p.T.linear() = Eigen::AngleAxisd(0.001 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        p.T.translation() = Eigen::Vector3d(0.1 * i * 10, 0.0, 30.0);  // 1 m per frame
        gt.push_back(p);
    }
    return gt;
}

TEST(Scoring, ConstantOffsetGivesThatError) {
    const auto gt = Line();
    auto est = gt;
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (auto& p : est) {
        p.T.translation() += Eigen::Vector3d(0.3, 0.4, 0.0);
        p.T.linear() = p.T.linear() * R;
    }
    const Score s = ScoreTrajectory(gt, est, nullptr);
    EXPECT_EQ(s.frames.size(), gt.size());
    EXPECT_NEAR(s.ate_all.mean, 0.5, 1e-9);
    EXPECT_NEAR(s.ate_all.rmse, 0.5, 1e-9);
    EXPECT_NEAR(s.are_all.mean, 2.0, 1e-9);
    EXPECT_NEAR(s.along_span.mean, 0.3, 1e-9);  // along x, the default span direction
    EXPECT_NEAR(s.frames.back().distance_m, 200.0, 1e-9);
    EXPECT_EQ(s.unmatched, 0);
}

// The error split along the span (x without a world), across it and vertically; no frame in
// a tower zone without a world: its statistics count none.
TEST(Scoring, ErrorDecomposesAlongAcrossAndVertical) {
    const auto gt = Line();
    auto est = gt;
    for (auto& p : est) p.T.translation() += Eigen::Vector3d(-1.0, 2.0, -3.0);
    const Score s = ScoreTrajectory(gt, est, nullptr);
    for (int zone : {0, 2}) {
        EXPECT_NEAR(s.along[zone].rmse, 1.0, 1e-9);
        EXPECT_NEAR(s.lateral[zone].rmse, 2.0, 1e-9);
        EXPECT_NEAR(s.vertical[zone].rmse, 3.0, 1e-9);
        EXPECT_EQ(s.vertical[zone].count, int(gt.size()));
    }
    EXPECT_EQ(s.along[1].count, 0);
    EXPECT_NEAR(s.frames[7].lateral_m, 2.0, 1e-9);
    EXPECT_DOUBLE_EQ(s.along_span.rmse, s.along[2].rmse);
}

TEST(Scoring, ScaleDriftShowsAsKittiTranslationRate) {
    const auto gt = Line();
    auto est = gt;
    for (auto& p : est) p.T.translation().x() *= 1.01;  // 1 % too long
    const Score s = ScoreTrajectory(gt, est, nullptr);
    EXPECT_NEAR(s.trans_err_pct, 1.0, 0.02);
    EXPECT_NEAR(s.rot_err_deg_per_100m, 0.0, 1e-9);
    EXPECT_GT(s.ate_all.max, 1.9);
}

TEST(Scoring, UnmatchedStampsAreCountedAndZonesSplit) {
    const auto gt = Line();
    std::vector<io::StampedPose> est(gt.begin(), gt.begin() + 100);
    est.push_back(gt.back());
    est.back().t += 5.0;  // no ground truth there
    worlds::World w;
    w.recipe.tower_zone_radius_m = 20.0;
    w.towers.resize(2);
    w.towers[0].base = Eigen::Vector3d(0, 0, 0);
    w.towers[1].id = 1;
    w.towers[1].base = Eigen::Vector3d(200, 0, 0);
    const Score s = ScoreTrajectory(gt, est, &w);
    EXPECT_EQ(s.unmatched, 1);
    EXPECT_EQ(s.ate_tower.count, 21);  // x = 0..20 m
    EXPECT_EQ(s.ate_span.count, 79);
    EXPECT_EQ(s.frames[5].zone.kind, worlds::Zone::Kind::kTower);
    EXPECT_EQ(s.frames[50].zone.kind, worlds::Zone::Kind::kSpan);
}

// Line() runs x = 0..200 m; towers at 0 and 200 m with 20 m zones: T0, S0, T1 in flight order.
TEST(Scoring, AreasInFlightOrderAndCruiseApartFromTheRamp) {
    auto gt = Line();
    // A ramp: the first 20 poses cover half the distance per step (half the cruise speed).
    for (int i = 0; i < 20; ++i) gt[i].T.translation().x() = 0.5 * i;
    for (std::size_t i = 20; i < gt.size(); ++i) gt[i].T.translation().x() = 10.0 + (i - 20.0);
    auto est = gt;
    for (std::size_t i = 0; i < est.size(); ++i) {
        est[i].T.translation().y() += i < 20 ? 2.0 : 0.5;  // worse on the ramp
    }
    worlds::World w;
    w.recipe.tower_zone_radius_m = 20.0;
    w.towers.resize(2);
    w.towers[0].base = Eigen::Vector3d(0, 0, 0);
    w.towers[1].id = 1;
    w.towers[1].base = Eigen::Vector3d(180, 0, 0);
    ScoreOptions o;
    o.cruise_speed_mps = 10.0;  // 1 m per 0.1 s
    const Score s = ScoreTrajectory(gt, est, &w, o);
    ASSERT_EQ(s.areas.size(), 3u);
    EXPECT_EQ(s.areas[0].name, "A");
    EXPECT_EQ(s.areas[0].zone.kind, worlds::Zone::Kind::kTower);
    EXPECT_EQ(s.areas[1].name, "B");
    EXPECT_EQ(s.areas[1].zone.kind, worlds::Zone::Kind::kSpan);
    EXPECT_EQ(s.areas[2].name, "C");
    EXPECT_EQ(s.areas[2].zone.index, 1);
    int n = 0;
    for (const AreaScore& a : s.areas) n += a.ate.count;
    EXPECT_EQ(n, static_cast<int>(gt.size()));
    // Cruise: everything after the ramp (the ramp's end pose straddles both speeds).
    EXPECT_GE(s.ate_cruise.count, static_cast<int>(gt.size()) - 22);
    EXPECT_LE(s.ate_cruise.count, static_cast<int>(gt.size()) - 19);
    EXPECT_NEAR(s.ate_cruise.mean, 0.5, 1e-9);
    EXPECT_GT(s.ate_all.mean, 0.6);
}

}  // namespace
}  // namespace spanbench::sim
