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
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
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
