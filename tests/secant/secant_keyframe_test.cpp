// The secant method's key-frame loop (Sec. V) through Localizer::process on a flight made in
// code: what a correction changes, where key frames are taken and how they are spaced.
#include <gtest/gtest.h>

#include <cmath>

#include "keyframe_scene.hpp"
#include "secant_towers.hpp"

namespace spanbench {
namespace {

using secant_scene::Flight;
using secant_scene::Fly;

// The defaults, but a 30 m scan for the matcher (a small likelihood grid: a fast test); the
// key-frame scan keeps its 100 m.
localizer::SecantLocalizerConfig Secant() {
    auto c = std::get<localizer::SecantLocalizerConfig>(localizer::DefaultConfig("secant"));
    c.scan.max_range_m = 30.0;
    return c;
}

// Started 0.8 m off across the wire, the first key frame puts the pose back. That jump is a
// position fix, not motion: the velocity must not take it, or the estimate drifts off again
// at 0.02·0.8/0.1 = 0.16 m/s (the alpha-beta gain of motion.cpp) until the next key frame.
TEST(SecantKeyframe, CorrectionMovesThePoseNotTheVelocity) {
    Flight flight;
    flight.frames = 40;
    Eigen::Isometry3d start_error = Eigen::Isometry3d::Identity();
    start_error.translation() = Eigen::Vector3d(0.0, 0.8, 0.0);
    const secant_scene::Run run = Fly(Secant(), flight, start_error);
    const std::vector<int> corrected = run.Corrected();
    ASSERT_FALSE(corrected.empty());
    double worst = 0.0;
    for (std::size_t k = corrected.front(); k < run.results.size(); ++k) {
        const Eigen::Vector3d e =
            run.results[k].T_map_lidar.translation() - run.truth[k].translation();
        worst = std::max(worst, std::hypot(e.y(), e.z()));
    }
    EXPECT_LT(worst, 0.06) << "first correction at frame " << corrected.front();
}

// From 5 m to 70 m along a span that starts at a tower: no correction while the sensor is
// within tower_clearance_m (horizontally) of the wire's end, corrections after.
TEST(SecantKeyframe, NoCorrectionNearATower) {
    Flight flight;
    flight.s0 = 5.0;
    flight.frames = 66;
    const localizer::SecantLocalizerConfig config = Secant();
    const double clearance = 40.0;  // the default tower_clearance_m
    const secant_scene::Run run = Fly(config, flight);
    const Eigen::Vector2d tower(0.0, 0.0);
    int outside = 0;
    for (int k : run.Corrected()) {
        const double d = (run.truth[k].translation().head<2>() - tower).norm();
        EXPECT_GE(d, clearance - 1.0) << "corrected at frame " << k;
        outside += d >= clearance;
    }
    EXPECT_GE(outside, 1);
}

// Towers come from the map alone: the ends of a wire with the tower's body below. A wire
// fitted to a fragment ends mid-span, above nothing: no tower there.
TEST(SecantKeyframe, TowersAreWireEndsAboveSteel) {
    const secant_scene::Wire wire;
    localizer::PriorMap map = secant_scene::MapOf(wire);
    std::vector<Eigen::Vector3d> fragment;
    for (double s = 100.0; s <= 250.0; s += 0.5) fragment.push_back(wire.Point(s));
    map.wires.push_back(localizer::FitWire(fragment, {}).model);
    const std::vector<Eigen::Vector2d> towers = localizer::TowerWireEnds(map, 8.0, 8.0, 20);
    ASSERT_EQ(towers.size(), 2u);
    EXPECT_NEAR(towers[0].x(), 0.0, 1e-3);
    EXPECT_NEAR(towers[1].x(), wire.L, 1e-3);
}

// The wire shows in every third scan only. Key frames are tried every keyframe_distance_m
// (9.5 m: every 10th frame at 1 m a frame) whether or not they are accepted, so a refused one
// is not retried at the next frames: corrections come at frames 30 and 60, where a tried
// key frame sees the wire (counting from the last accepted one gave 12, 24, 36, ...).
TEST(SecantKeyframe, SpacingCountsFromTheLastAttempt) {
    Flight flight;
    flight.frames = 64;
    flight.wire_visible = [](int k) { return k % 3 == 0; };
    localizer::SecantLocalizerConfig config = Secant();
    config.keyframe_distance_m = 9.5;
    const secant_scene::Run run = Fly(config, flight);
    EXPECT_EQ(run.Corrected(), (std::vector<int>{30, 60}));
}

}  // namespace
}  // namespace spanbench
