// One wire of known radius: hit geometry, hit rates single vs divergence, mixed returns, missing
// sections, and the curve sampling bound.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "spanbench/sim/lidar.hpp"

namespace spanbench::sim {
namespace {

using test::AddWallX;
using test::AddWire;
using test::SidewaysLidar;

constexpr double kDiameter = 0.022;

// A straight-ish wire along y at x = D, z = 0 (a = 1e5 m: sag 4.5 mm over 60 m).
worlds::World WireWorld(double D) {
    worlds::World w;
    AddWire(w, {D, -30, 0}, {D, 30, 0}, 1e5, kDiameter);
    return w;
}

// Distance from a world point to the wire axis.
double AxisDistance(const worlds::World& w, const Eigen::Vector3d& p) {
    return w.wires[0].curve.Distance(p);
}

struct Counts {
    int wire = 0, frames = 0;
};

Counts CountWireHits(const worlds::World& world, const LidarConfig& c, int frames,
                     const FaultConfig& faults = {}) {
    const WorldScene scene(world);
    const LidarSimulator sim(scene, c, faults, 11);
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        100.0);
    Counts n;
    for (int f = 0; f < frames; ++f) {
        for (const ScanPoint& p : sim.Simulate(still, f).points) {
            n.wire += p.label == static_cast<std::uint16_t>(worlds::Label::kConductor);
        }
        ++n.frames;
    }
    return n;
}

TEST(Wire, HitsLieOnTheWireSurface) {
    const worlds::World world = WireWorld(20.0);
    LidarConfig c = SidewaysLidar();
    c.beam_mode = BeamMode::kSingle;
    c.range_noise_sigma_m = 0.0;
    const WorldScene scene(world);
    const LidarSimulator sim(scene, c, {}, 1);
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        10.0);
    int hits = 0;
    for (int f = 0; f < 10; ++f) {
        for (const ScanPoint& p : sim.Simulate(still, f).points) {
            const Eigen::Vector3d q = c.T_body_lidar * Eigen::Vector3d(p.x, p.y, p.z);
            // Azimuth ≈ 0 (straight ahead) and the point on the near surface of the tube.
            EXPECT_NEAR(std::atan2(-p.y, p.x), 0.0, 0.5 * kDiameter / 20.0 + 1e-3);
            EXPECT_NEAR(AxisDistance(world, q), 0.5 * kDiameter, 3e-3);
            EXPECT_LT(q.x(), 20.0);
            ++hits;
        }
    }
    EXPECT_GT(hits, 10);
}

TEST(Wire, SingleRayHitRateMatchesAngularSize) {
    for (double D : {20.0, 50.0}) {
        LidarConfig c = SidewaysLidar();
        c.beam_mode = BeamMode::kSingle;
        const Counts n = CountWireHits(WireWorld(D), c, 30);
        // P(hit) per ring and revolution = angular width / azimuth step.
        const double expected = (kDiameter / D) / (c.azimuth_step_deg() * M_PI / 180.0);
        const double rate = static_cast<double>(n.wire) / (16.0 * n.frames);
        EXPECT_NEAR(rate, expected, 0.08) << "D = " << D;
    }
}

TEST(Wire, DivergenceRaisesTheHitRate) {
    for (double D : {20.0, 50.0}) {
        LidarConfig single = SidewaysLidar();
        single.beam_mode = BeamMode::kSingle;
        LidarConfig wide = SidewaysLidar();
        wide.beam_mode = BeamMode::kDivergence;
        const Counts a = CountWireHits(WireWorld(D), single, 20);
        const Counts b = CountWireHits(WireWorld(D), wide, 20);
        EXPECT_GT(b.wire, 1.5 * a.wire) << "D = " << D;
    }
}

// Wall behind the wire: classify each world point as on the wire, on the wall, or between.
struct Mix {
    int wire = 0, wall = 0, between = 0;
};
Mix Classify(double wall_x, ReturnMode mode) {
    worlds::World world = WireWorld(20.0);
    AddWallX(world, wall_x);
    LidarConfig c = SidewaysLidar();
    c.range_noise_sigma_m = 0.0;
    c.return_mode = mode;
    const WorldScene scene(world);
    const LidarSimulator sim(scene, c, {}, 1);
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        10.0);
    Mix m;
    for (int f = 0; f < 10; ++f) {
        for (const ScanPoint& p : sim.Simulate(still, f).points) {
            const Eigen::Vector3d q = c.T_body_lidar * Eigen::Vector3d(p.x, p.y, p.z);
            // Off-axis sub-rays put a partial wire echo up to ~3 cm beside the wire along the
            // beam axis, so classify by depth (x), which is the range to first order.
            if (std::abs(q.y()) > 6.0) continue;
            if (q.x() > 19.98 && q.x() < 20.005) {
                ++m.wire;
            } else if (std::abs(q.x() - wall_x) < 5e-3) {
                ++m.wall;
            } else if (q.x() > 20.005 && q.x() < wall_x) {
                ++m.between;
            }
        }
    }
    return m;
}

TEST(Wire, ReturnModesSeparateWireAndBackground) {
    const Mix strongest = Classify(25.0, ReturnMode::kStrongest);
    const Mix last = Classify(25.0, ReturnMode::kLast);
    const Mix dual = Classify(25.0, ReturnMode::kDual);
    EXPECT_GT(strongest.wire, 10);
    EXPECT_EQ(strongest.between, 0);  // 5 m apart: two echoes, never a mixed range
    EXPECT_EQ(last.wire, 0);          // the wall behind is always the last echo
    EXPECT_EQ(last.between, 0);
    EXPECT_GE(dual.wire, strongest.wire);
    EXPECT_GT(dual.wall, strongest.wall);
    EXPECT_EQ(dual.between, 0);
}

TEST(Wire, CloseBackgroundGivesMixedRanges) {
    const Mix m = Classify(20.4, ReturnMode::kStrongest);  // within return_separation_m
    EXPECT_GT(m.between, 5);
}

TEST(Wire, MissingSectionProducesNoPoints) {
    const worlds::World world = WireWorld(20.0);
    FaultConfig faults;
    faults.missing_sections.push_back({0, 27.0, 6.0});  // y in [−3, 3]
    const std::vector<WireGap> gaps = ResolveWireGaps(faults, world, 1);
    LidarConfig c = SidewaysLidar();
    const WorldScene scene(world, gaps);
    const LidarSimulator sim(scene, c, faults, 1);
    const ConstantTwistTrajectory still(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), 0.0,
                                        10.0);
    int inside = 0, outside = 0;
    for (int f = 0; f < 20; ++f) {
        for (const ScanPoint& p : sim.Simulate(still, f).points) {
            const Eigen::Vector3d q = c.T_body_lidar * Eigen::Vector3d(p.x, p.y, p.z);
            (std::abs(q.y()) < 3.0 - 0.5 * kDiameter ? inside : outside)++;  // end caps
        }
    }
    EXPECT_EQ(inside, 0);
    EXPECT_GT(outside, 20);
}

TEST(Wire, MissingFractionRemovesThatShare) {
    worlds::World world = WireWorld(20.0);
    FaultConfig faults;
    faults.missing_fraction = 0.25;
    faults.missing_section_length_m = 5.0;
    double removed = 0.0;
    for (const WireGap& g : ResolveWireGaps(faults, world, 4)) removed += g.s_end_m - g.s_begin_m;
    EXPECT_NEAR(removed, 0.25 * 60.0, 5.0);
}

TEST(Wire, SampledCurveStaysWithinOneMillimetre) {
    const worlds::Catenary curve({0, 0, 30}, {400, 0, 35}, 1787.0);
    const std::vector<double> s = SampleCatenary(curve, 0.0, curve.length());
    ASSERT_GT(s.size(), 50u);
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
        const Eigen::Vector3d a = curve.Point(s[i]), b = curve.Point(s[i + 1]);
        for (double u : {0.25, 0.5, 0.75}) {
            worst = std::max(worst, curve.Distance(a + u * (b - a)));
        }
    }
    EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace spanbench::sim

namespace spanbench::sim {
namespace {

// docs/physical-defaults.md, observation geometry: a 400 m span (sag 11.2 m, Ø 22 mm), thin rays at
// 10 Hz, 3 cm noise. Upright sensor at mid-span; wire points per scan as the quick model says.
double WirePointsPerScan(double lateral_m, double height_m) {
    worlds::World w;
    const double a = worlds::Catenary::ParameterFromSagRatio(400.0, 11.2 / 400.0);
    AddWire(w, {0, 0, 50}, {400, 0, 50}, a, kDiameter);
    const double z_mid = w.wires[0].curve.Z(200.0);
    LidarConfig c;
    c.beam_mode = BeamMode::kSingle;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(200.0, -lateral_m, z_mid + height_m);
    const WorldScene scene(w);
    const LidarSimulator sim(scene, c, {}, 3);
    const ConstantTwistTrajectory still(T, Eigen::Vector3d::Zero(), 0.0, 100.0);
    int n = 0;
    const int frames = 20;
    for (int f = 0; f < frames; ++f) n += static_cast<int>(sim.Simulate(still, f).points.size());
    return static_cast<double>(n) / frames;
}

TEST(Wire, ObservationGeometryMatchesTheQuickModel) {
    const double below = WirePointsPerScan(15.0, -5.0);  // table: ~12
    const double far = WirePointsPerScan(20.0, -8.0);    // table: ~4
    // Level with the lowest point only the +1° ring reaches the rising wire (at ±62 m, grazing):
    // this pose gives ~2 points, not the table's ~8 (its pose is not stated), so only the
    // ordering is checked for the level case.
    const double level = WirePointsPerScan(15.0, 0.0);
    EXPECT_GT(below, 6.0);
    EXPECT_LT(below, 24.0);
    EXPECT_GT(far, 1.5);
    EXPECT_LT(far, 10.0);
    EXPECT_GT(below, far);
    EXPECT_LT(level, below);
}

}  // namespace
}  // namespace spanbench::sim
