// Correlative scan matcher: branch-and-bound equals brute force; recovers known offsets.
#include "spanbench/localizer/csm.hpp"

#include <gtest/gtest.h>

#include "scenes.hpp"

namespace spanbench::localizer {
namespace {

using test::Pose;

TEST(Csm, BranchAndBoundEqualsBruteForceOnRandomScenes) {
    CsmConfig c;
    c.window_xy_m = 2.0;
    c.window_z_m = 0.8;
    c.window_yaw_deg = 3.0;
    c.refine = false;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        // Seeds 5..8 with the motion prior on: the bound must include the prior's maximum.
        c.prior_weight_per_m2 = seed > 4 ? 0.05 * double(seed - 4) : 0.0;
        c.prior_weight_per_deg2 = seed > 4 ? 0.01 * double(seed - 4) : 0.0;
        const auto scene = test::RandomScene(seed, 150);
        CorrelativeMatcher m(c);
        m.SetReference(test::ToFloat(scene));
        random::Stream rng(random::Key(seed, 9));
        const Eigen::Isometry3d T_true = Pose(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5),
                                              rng.Uniform(-0.5, 0.5), rng.Uniform(-2.5, 2.5));
        const auto scan = test::ToSensor(scene, T_true, 0.05, seed);
        // A guess off by a random offset; ties and plateaus are common on the coarse lattice.
        const CsmMatch bnb = m.Match(scan, Eigen::Isometry3d::Identity(), true);
        const CsmMatch brute = m.Match(scan, Eigen::Isometry3d::Identity(), false);
        ASSERT_TRUE(bnb.found);
        EXPECT_EQ(bnb.score, brute.score) << "seed " << seed;
        EXPECT_EQ(bnb.candidate, brute.candidate) << "seed " << seed;
        EXPECT_TRUE(bnb.T_map_scan.isApprox(brute.T_map_scan)) << "seed " << seed;
        EXPECT_LT(bnb.nodes, brute.nodes / 4) << "seed " << seed;
    }
}

TEST(Csm, BranchAndBoundEqualsBruteForceWithTiesOnEmptyOverlap) {
    // A scan far from every reference point scores 0 everywhere: both pick candidate 0.
    CsmConfig c;
    c.refine = false;
    CorrelativeMatcher m(c);
    m.SetReference(test::ToFloat(test::RandomScene(3, 50)));
    const std::vector<Eigen::Vector3f> scan(10, Eigen::Vector3f(500, 500, 500));
    const CsmMatch bnb = m.Match(scan, Eigen::Isometry3d::Identity(), true);
    const CsmMatch brute = m.Match(scan, Eigen::Isometry3d::Identity(), false);
    EXPECT_EQ(bnb.score, 0);
    EXPECT_EQ(bnb.candidate, brute.candidate);
    EXPECT_EQ(bnb.candidate, 0);
}

// Parallel dense lines along x, much longer than the scan: the score is flat along x.
std::vector<Eigen::Vector3d> Lines(double half_length_m) {
    std::vector<Eigen::Vector3d> pts;
    for (double x = -half_length_m; x <= half_length_m; x += 0.05) {
        for (const auto& yz :
             {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 1), Eigen::Vector2d(-4, 2)})
            pts.emplace_back(x, yz.x(), yz.y());
    }
    return pts;
}

TEST(Csm, MotionPriorResolvesTheDegenerateDirectionToThePrediction) {
    CsmConfig c;
    c.refine = false;
    c.window_yaw_deg = 0.0;
    const Eigen::Isometry3d T_true = Pose(0.0, 0.6, -0.4, 0.0);
    const auto scan = test::ToSensor(Lines(10.0), T_true, 0.0, 1);
    const Eigen::Isometry3d guess = Pose(1.2, 0.0, 0.0, 0.0);  // 1.2 m off along the lines
    for (bool bnb : {true, false}) {
        CorrelativeMatcher plain(c);
        plain.SetReference(test::ToFloat(Lines(40.0)));
        // Without the prior every x ties; the smallest index, the window's corner, wins.
        const CsmMatch p = plain.Match(scan, guess, bnb);
        EXPECT_NEAR(p.T_map_scan.translation().x(), 1.2 - 3.2, 1e-9);
        c.prior_weight_per_m2 = 0.05;
        CorrelativeMatcher prior(c);
        prior.SetReference(test::ToFloat(Lines(40.0)));
        const CsmMatch m = prior.Match(scan, guess, bnb);
        c.prior_weight_per_m2 = 0.0;
        ASSERT_TRUE(m.found);
        EXPECT_NEAR(m.T_map_scan.translation().x(), 1.2, 1e-9);  // the prediction
        EXPECT_NEAR(m.T_map_scan.translation().y(), 0.6, 0.21);  // constrained: corrected
        EXPECT_NEAR(m.T_map_scan.translation().z(), -0.4, 0.21);
        EXPECT_EQ(m.score, p.score);  // the reported score is the likelihood alone
    }
}

TEST(Csm, LinesDrawnInTheGridScoreEvenlyAlongSparseSamples) {
    // A wire sampled every 2 m at points that move with the sensor: without drawing the lines
    // the match snaps back onto the old samples; with them the prediction (0.8 m on) is kept.
    std::vector<Eigen::Vector3d> ref, now;
    for (double x = -29.87; x <= 30; x += 2.0) {
        for (double dy : {0.0, 0.15})
            ref.emplace_back(x, 2.0 + dy, 1.0), now.emplace_back(x + 0.8, 2.0 + dy, 1.0);
    }
    CsmConfig c;
    c.refine = false;
    c.window_yaw_deg = 0.0;
    c.prior_weight_per_m2 = 0.05;
    const Eigen::Isometry3d guess = Pose(0.8, 0.0, 0.0, 0.0);
    const auto scan = test::ToSensor(now, guess, 0.0, 2);
    CorrelativeMatcher sparse(c);
    sparse.SetReference(test::ToFloat(ref));
    EXPECT_NEAR(sparse.Match(scan, guess).T_map_scan.translation().x(), 0.0, 1e-9);
    c.refine_structure_radius_m = 4.5;
    CorrelativeMatcher drawn(c);
    drawn.SetReference(test::ToFloat(ref));
    EXPECT_NEAR(drawn.Match(scan, guess).T_map_scan.translation().x(), 0.8, 1e-9);
}

TEST(Csm, RecoversKnownOffset) {
    const auto scene = test::RandomScene(42);
    CsmConfig c;  // defaults: 0.4 m cells, +-3 m, +-6 deg
    CorrelativeMatcher m(c);
    m.SetReference(test::ToFloat(scene));
    const Eigen::Isometry3d T_true = Pose(1.3, -2.1, 0.5, 4.0);
    const auto scan = test::ToSensor(scene, T_true, 0.03, 42);
    const CsmMatch r = m.Match(scan, Eigen::Isometry3d::Identity());
    ASSERT_TRUE(r.found);
    test::ExpectPoseNear(r.T_map_scan, T_true, 0.3, 0.2);
    EXPECT_GT(r.normalized_score, 0.5);
}

TEST(Csm, KeepsRollAndPitchOfTheGuess) {
    const auto scene = test::RandomScene(7);
    CorrelativeMatcher m(CsmConfig{});
    m.SetReference(test::ToFloat(scene));
    const Eigen::Isometry3d T_true = Pose(-0.7, 0.9, -0.3, -2.0, 2.0, -1.5);
    const auto scan = test::ToSensor(scene, T_true, 0.03, 7);
    Eigen::Isometry3d guess = Pose(0, 0, 0, 0, 2.0, -1.5);
    const CsmMatch r = m.Match(scan, guess);
    test::ExpectPoseNear(r.T_map_scan, T_true, 0.3, 0.2);
}

}  // namespace
}  // namespace spanbench::localizer
