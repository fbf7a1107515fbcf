// An experiment's `score_first_frame`: every method runs from the start, only the frames from
// the window on are scored, timed and counted (a hand-made estimate 10 m off before frame 10).
#include <gtest/gtest.h>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/loop/experiment.hpp"

namespace spanbench::loop {
namespace {

TEST(ScoreWindow, OnlyTheFramesFromTheFirstOnAreScored) {
    const worlds::World world = fixtures::DefaultWorld();
    std::vector<io::StampedPose> gt;
    MethodRun run;
    run.name = "m";
    for (int k = 0; k < 20; ++k) {
        io::StampedPose p;
        p.t = 0.125 * k;  // exact in a TUM line, as the recorded stamps are
        p.T = Eigen::Isometry3d::Identity();
        p.T.translation() = Eigen::Vector3d(k, 0, 20);
        gt.push_back(p);
        if (k < 10) p.T.translation().y() += 10.0;  // 10 m off before the window
        run.estimate.push_back(p);
        FrameLog f;
        f.frame = k;
        f.t = p.t;
        f.wall_ms = k;
        f.status = localizer::Status::kOk;
        f.has_covariance = true;  // sigma 0.1 m: protection levels under the alert limits
        f.position_covariance = 0.01 * Eigen::Matrix3d::Identity();
        run.log.push_back(f);
    }
    ScoreSettings all;
    const MethodResult whole = ScoreRun(run, gt, world, all);
    EXPECT_NEAR(whole.score.ate_all.mean, 5.0, 1e-6);  // half the frames 10 m off
    EXPECT_EQ(whole.frame_ms.size(), 20u);
    EXPECT_EQ(whole.confidently_wrong_frames, 10);
    EXPECT_EQ(whole.integrity.horizontal.hazardous, 10);
    ScoreSettings window;
    window.first_frame = 10;
    const MethodResult w = ScoreRun(run, gt, world, window);
    EXPECT_EQ(w.score.ate_all.count, 10);
    EXPECT_NEAR(w.score.ate_all.mean, 0.0, 1e-6);
    ASSERT_EQ(w.frame_ms.size(), 10u);
    EXPECT_EQ(w.frame_ms.front(), 10.0);  // frames 10..19
    EXPECT_EQ(w.confidently_wrong_frames, 0);
    EXPECT_EQ(w.integrity.horizontal.frames, 10);
    EXPECT_EQ(w.integrity.horizontal.hazardous, 0);
    // A window past the run's end scores its last two frames.
    window.first_frame = 50;
    EXPECT_EQ(ScoreRun(run, gt, world, window).score.ate_all.count, 2);
}

}  // namespace
}  // namespace spanbench::loop
