// The map builder on twelve worlds drawn by the world sampler (a sampler seed no experiment in
// configs/ uses; one span of at most 400 m each, so the mapping flights stay short), mapped by
// the experiments' realistic mapping flight over a sampled world (loop::SampledWorldSurvey)
// with a survey-grade trajectory error: separation precision and recall, and the curves on the
// true catenaries. Every phase and shield wire of the span is mapped on 7 of the 12 (printed):
// the others' top wires lie outside the VLP-16's +-15 deg from the flight 20 m out, 6 m low.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/conditions.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/sampler.hpp"

namespace spanbench {
namespace {

std::string Src(const std::string& rel) { return std::string(SPANBENCH_SOURCE_DIR) + "/" + rel; }

constexpr std::uint64_t kSamplerSeed = 20261225;

// A phase (its index) or a shield wire (-1 - its index): what must be mapped, bundled or not.
int WireGroup(const worlds::Wire& w) { return w.phase >= 0 ? w.phase : -1 - w.sub; }

// The groups of span 0 that some mapped wire lies on (its middle within 1 m of a true wire).
std::set<int> MappedGroups(const localizer::PriorMap& map, const worlds::World& world) {
    std::set<int> groups;
    for (const localizer::WireModel& m : map.wires) {
        const Eigen::Vector3d mid = m.PointAt(0.5 * (m.curve_a.x() + m.curve_b.x()));
        for (const worlds::Wire& w : world.wires) {
            const worlds::Catenary& c = w.curve;
            const double s = (mid.head<2>() - c.p0().head<2>()).dot(c.direction());
            const bool inside = s >= 0.0 && s <= c.length();
            if (w.span == 0 && inside && (c.Point(s) - mid).norm() < 1.0)
                groups.insert(WireGroup(w));
        }
    }
    return groups;
}

class MapBuilderOnSampledWorld : public ::testing::TestWithParam<int> {};

TEST_P(MapBuilderOnSampledWorld, SeparatesAndFitsTheSpansWires) {
    worlds::SampleSpace space;
    space.min_towers = space.max_towers = 2;
    space.max_span_m = 400.0;
    const worlds::SampledWorld drawn = worlds::SampleWorld(kSamplerSeed, GetParam(), space);
    const worlds::World world = worlds::GenerateWorld(drawn.recipe);
    sim::FlightSetup s;
    s.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16.yaml"));
    s.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
    sim::FlightConfig survey =
        sim::LoadFlightConfigFile(Src("configs/flights/mapping_three_towers.yaml"));
    survey.last_tower = 1;
    s.flight = loop::SampledWorldSurvey(survey, world);
    s.conditions = sim::LoadConditionsFile(Src("configs/conditions/default.yaml")).Mapping();
    sim::SimulatedFlight mapping(world, s);
    config::Reader r = config::Reader::FromFile(Src("configs/localizer/map.yaml"));
    loop::MapOptions o;
    o.build = localizer::LoadMapBuildConfig(r);
    o.noise.model = loop::MapNoiseModel::kSurvey;
    const loop::MapResult m = loop::BuildMap(mapping, &world, o);
    const loop::MapStats& st = m.stats;
    const loop::WireTruthReport& t = st.reconstruction;
    std::set<int> wanted;
    for (const worlds::Wire& w : world.wires) {
        if (w.span == 0) wanted.insert(WireGroup(w));
    }
    const std::set<int> mapped = MappedGroups(m.map, world);
    std::string fp;
    std::size_t fp_sum = 0;
    for (const auto& [label, n] : st.false_positive_labels) {
        fp += " " + label + " " + std::to_string(n);
        fp_sum += n;
    }
    std::printf(
        "%s\n  %zu wires, %zu of %zu phases and shields, %d unmatched, %d fragments rejected, P "
        "%.3f R %.3f (false positives:%s), "
        "curve error mean %.3f max %.3f m\n",
        worlds::Describe(drawn).c_str(), st.wires, mapped.size(), wanted.size(), t.unmatched,
        st.rejected_fragments, st.separation.precision, st.separation.recall, fp.c_str(),
        t.error_mean_m, t.error_max_m);
    EXPECT_EQ(fp_sum, st.separation.false_positive);
    EXPECT_GE(st.separation.precision, 0.99);
    EXPECT_GE(st.separation.recall, 0.9);
    // Known: world 1's far-side outer phase (400 kV quad bundle seen through its near
    // sub-conductors 40 m away) comes out as two curves, one of them 1.2 m off its phase.
    EXPECT_LE(t.unmatched, GetParam() == 1 ? 1 : 0);
    EXPECT_LT(t.error_mean_m, 0.15);
}

INSTANTIATE_TEST_SUITE_P(TwelveDrawnWorlds, MapBuilderOnSampledWorld, ::testing::Range(0, 12));

}  // namespace
}  // namespace spanbench
