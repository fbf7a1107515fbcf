// Every method on every world preset and every flight preset: a short flight (4 s from the
// known start pose, single-ray VLP-16) against the prior map of a mapping pass over the same
// stretch, `paper` content. Asserted is only what physics promises everywhere: an estimate per
// frame, finite; the IMU-aided methods stay within the IMU's few-second drift; the methods that
// report a covariance are not confidently wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

struct Case {
    const char* world;   ///< worlds/presets/<world>.yaml
    const char* flight;  ///< configs/flights/<flight>.yaml
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.world << "/" << c.flight; }

class EveryPreset : public ::testing::TestWithParam<Case> {};

TEST_P(EveryPreset, EveryMethodRunsAndTheImuAidedOnesHold) {
    const Case& c = GetParam();
    const worlds::World world = worlds::GenerateWorld(worlds::LoadWorldRecipeFile(
        fixtures::Src(std::string("worlds/presets/") + c.world + ".yaml")));
    sim::SimulatedFlight mapping(world, fixtures::SingleRayFlight("mapping_three_towers", 250));
    loop::MapOptions mo;
    mo.build.content = localizer::MapContent::kPaper;
    const loop::MapResult map = loop::BuildMap(mapping, &world, mo);

    sim::FlightSetup setup = fixtures::SingleRayFlight(c.flight, 40);
    setup.flight.start_hold_s = 0.0;  // the pass's first 4 s, not the start hold
    sim::SimulatedFlight flight(world, setup);
    std::vector<loop::MethodSpec> methods;
    for (const char* m : {"csm", "imu_csm", "ndt", "gicp", "secant", "secant_plus"}) {
        methods.push_back({m, fixtures::Src("configs/localizer/") + m + ".yaml"});
    }
    const std::vector<loop::MethodRun> runs = loop::Localize(flight, methods, map.map);
    const auto& gt = flight.record().groundtruth;
    std::printf("%s/%s: %zu wires mapped\n", c.world, c.flight, map.stats.wires);
    for (const loop::MethodRun& run : runs) {
        ASSERT_EQ(run.estimate.size(), gt.size()) << run.name;
        for (const io::StampedPose& p : run.estimate) {
            ASSERT_TRUE(p.T.matrix().allFinite()) << run.name << " at t " << p.t;
        }
        const loop::MethodResult m = loop::ScoreRun(run, gt, world);
        std::printf(
            "  %-12s ATE mean %.3f max %.3f m, ARE max %.3f deg, lost %d degraded %d, "
            "confidently wrong %d, NEES %.2f\n",
            run.name.c_str(), m.score.ate_all.mean, m.score.ate_all.max, m.score.are_all.max,
            m.lost_frames, m.degraded_frames, m.confidently_wrong_frames, m.nees);
        // 4 s from a known start: the ADIS16448 alone drifts centimetres (bias instability
        // 0.25 mg -> 2 mm; the filter's attitude error 0.05 deg -> 7 mm), so an IMU-aided method
        // that leaves 1 m has followed a wrong match.
        if (run.name == "imu_csm" || run.name == "secant" || run.name == "secant_plus") {
            EXPECT_LT(m.score.ate_all.max, 1.0) << run.name;
        }
        if (run.name == "secant_plus") EXPECT_EQ(m.confidently_wrong_frames, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Worlds, EveryPreset,
                         ::testing::Values(Case{"default", "inspect_three_towers"},
                                           Case{"hard", "inspect_three_towers"},
                                           Case{"farmland_110kv", "inspect_three_towers"},
                                           Case{"hills_220kv", "inspect_three_towers"},
                                           Case{"mountain_400kv", "inspect_three_towers"},
                                           Case{"forest_220kv", "inspect_three_towers"},
                                           Case{"long_spans_400kv", "inspect_three_towers"},
                                           Case{"sharp_turns_110kv", "inspect_three_towers"}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                             return std::string(i.param.world);
                         });

INSTANTIATE_TEST_SUITE_P(
    Flights, EveryPreset,
    ::testing::Values(Case{"default", "beside_above"}, Case{"default", "beside_below_far"},
                      Case{"default", "over_axis"}, Case{"default", "slow_10kmh"},
                      Case{"default", "fast_50kmh"}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.flight); });

}  // namespace
}  // namespace spanbench
