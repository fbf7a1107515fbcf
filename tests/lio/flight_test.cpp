// lio in the closed loop under realistic conditions: the default world mapped by a single-ray
// mapping pass (60 s at 10 km/h, survey-grade map trajectory, `full` map), then the inspection
// pass at 20 km/h (25 s: the first tower zone and 100 m into the span) without a start hold,
// the IMU's turn-on biases, mounting and clock errors and the conductors' weather drawn by
// configs/conditions/default.yaml.
#include <gtest/gtest.h>

#include <cstdio>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/conditions.hpp"
#include "spanbench/sim/recorder.hpp"

namespace spanbench {
namespace {

using fixtures::Src;

TEST(LioOnTheDefaultWorld, HoldsAtTheTowerUnderRealisticConditions) {
    const worlds::World world = fixtures::DefaultWorld();
    const sim::Conditions conditions =
        sim::LoadConditionsFile(Src("configs/conditions/default.yaml"));
    sim::FlightSetup mapping = fixtures::SingleRayFlight("mapping", 600);
    mapping.conditions = conditions.Mapping();
    sim::SimulatedFlight mapping_flight(world, mapping);
    config::Reader r = config::Reader::FromFile(Src("configs/localizer/map.yaml"));
    loop::MapOptions o;
    o.build = localizer::LoadMapBuildConfig(r);
    o.noise.model = loop::MapNoiseModel::kSurvey;
    const std::vector<loop::MapResult> maps =
        loop::BuildMaps(mapping_flight, &world, o, {localizer::MapContent::kFull});

    sim::FlightSetup inspect = fixtures::SingleRayFlight("inspect", 250);
    inspect.conditions = conditions.Inspection();
    sim::SimulatedFlight inspection_flight(world, inspect);
    sim::FrameList inspection(inspection_flight);
    loop::MethodSpec spec;
    spec.name = "lio";
    spec.config_file = Src("configs/localizer/lio.yaml");
    const std::vector<loop::MethodRun> runs = loop::Localize(inspection, {spec}, maps[0].map);
    const loop::MethodResult m = loop::ScoreRun(runs[0], inspection.record().groundtruth, world);
    const loop::FrameTiming t = loop::TimingOf(m.frame_ms);
    std::printf(
        "lio: ATE mean %.3f m (tower %.3f, span %.3f), along-span rms %.3f m, ARE mean "
        "%.3f deg; frame %.1f / p95 %.1f ms; degraded %d lost %d\n",
        m.score.ate_all.mean, m.score.ate_tower.mean, m.score.ate_span.mean,
        m.score.along_span.rmse, m.score.are_all.mean, t.mean, t.p95, m.degraded_frames,
        m.lost_frames);
    ASSERT_GT(m.score.ate_tower.count, 0) << "the flight must pass the tower";
    // The target at the towers (a lattice tower's planes pin all six degrees of freedom;
    // the map's own survey-grade error is 0.03-0.05 m).
    EXPECT_LT(m.score.ate_tower.mean, 0.3);
    // In the span the along-line direction is weak (ground and parallel wires): the IMU
    // carries it (measured 0.13 m here; the any-world target is half a metre).
    EXPECT_LT(m.score.ate_all.mean, 0.5);
    EXPECT_EQ(m.lost_frames, 0);
}

}  // namespace
}  // namespace spanbench
