// secant_plus on worlds nobody tuned it on: six worlds drawn by the world sampler (a sampler
// seed no experiment in configs/ uses), each mapped by a realistic one-span mapping flight
// with a survey-grade trajectory error, then flown by two drawn inspection patterns (beside
// the line, hovering at the towers) under realistic conditions without a start hold (the
// filter meets the IMU's turn-on biases in flight), against both map contents. Short
// corridors (one span of at most 400 m) keep the flights short; the any_world experiment
// covers the long spans and the flight over the axis, where a level VLP-16 sees a handful of
// wire returns per scan (docs/design.md, "What a level VLP-16 sees over the axis").
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/conditions.hpp"
#include "spanbench/sim/flight_sampler.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/sampler.hpp"

namespace spanbench {
namespace {

using fixtures::Src;

constexpr std::uint64_t kSamplerSeed = 20261225;
constexpr int kInspectionFrames = 250;  // 25 s: the tower zone and well into the span

worlds::SampleSpace ShortCorridors() {
    worlds::SampleSpace s;
    s.min_towers = s.max_towers = 2;
    s.max_span_m = 400.0;
    return s;
}

sim::FlightSetup FlightOf(const std::string& flight, const sim::FlightConditions& conditions) {
    sim::FlightSetup s;
    s.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16.yaml"));
    s.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
    s.flight = sim::LoadFlightConfigFile(Src("configs/flights/" + flight + ".yaml"));
    s.flight.last_tower = 1;
    s.conditions = conditions;
    return s;
}

struct Cell {
    std::string name;
    double ate_mean_m = 0.0;
    int lost = 0;
};

class SecantPlusOnSampledWorld : public ::testing::TestWithParam<int> {};

TEST_P(SecantPlusOnSampledWorld, HoldsWithoutStartHoldOnBothMaps) {
    const int index = GetParam();
    const worlds::SampledWorld drawn = worlds::SampleWorld(kSamplerSeed, index, ShortCorridors());
    std::printf("%s\n", worlds::Describe(drawn).c_str());
    const worlds::World world = worlds::GenerateWorld(drawn.recipe);
    const sim::Conditions conditions =
        sim::LoadConditionsFile(Src("configs/conditions/default.yaml"));

    sim::FlightSetup mapping = FlightOf("mapping_three_towers", conditions.Mapping());
    mapping.flight = sim::ClearFlight(mapping.flight, world);
    sim::SimulatedFlight mapping_flight(world, mapping);
    config::Reader r = config::Reader::FromFile(Src("configs/localizer/map.yaml"));
    loop::MapOptions o;
    o.build = localizer::LoadMapBuildConfig(r);
    o.noise.model = loop::MapNoiseModel::kSurvey;

    const std::vector<loop::MapResult> maps = loop::BuildMaps(
        mapping_flight, &world, o, {localizer::MapContent::kPaper, localizer::MapContent::kFull});
    std::vector<Cell> cells;
    for (const sim::FlightKind kind : {sim::FlightKind::kBeside, sim::FlightKind::kHover}) {
        sim::FlightSetup inspect = FlightOf("inspect_three_towers", conditions.Inspection());
        inspect.flight = sim::SampleFlight(inspect.flight, world, kSamplerSeed, index, kind);
        inspect.flight.start_hold_s = 0.0;
        inspect.max_frames = kInspectionFrames;
        sim::SimulatedFlight inspection_flight(world, inspect);
        sim::FrameList inspection(inspection_flight);
        for (const loop::MapResult& map : maps) {
            const localizer::MapContent content = map.map.content;
            inspection.Rewind();
            loop::MethodSpec spec;
            spec.name = "secant_plus";
            spec.config_file = Src("configs/localizer/secant_plus.yaml");
            const std::vector<loop::MethodRun> runs = loop::Localize(inspection, {spec}, map.map);
            const loop::MethodResult m =
                loop::ScoreRun(runs[0], inspection.record().groundtruth, world);
            Cell c{
                std::string(sim::FlightKindName(kind)) + "/" + localizer::MapContentName(content),
                m.score.ate_all.mean, m.lost_frames};
            std::printf("  %-16s %zu wires, %.0f km/h: ATE mean %.3f m, max %.3f m, lost %d\n",
                        c.name.c_str(), map.stats.wires, inspect.flight.speed_kmh, c.ate_mean_m,
                        m.score.ate_all.max, c.lost);
            cells.push_back(c);
        }
    }
    for (const Cell& c : cells) {
        // The any-world target: half a metre, never lost. The physical limit along a span is
        // centimetres to a metre (the bound of the any_world report), across it centimetres.
        EXPECT_LT(c.ate_mean_m, 0.5) << c.name;
        EXPECT_EQ(c.lost, 0) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(SixDrawnWorlds, SecantPlusOnSampledWorld, ::testing::Range(0, 6));

}  // namespace
}  // namespace spanbench
