// The flight sampler: every pattern drawn in range, reproducible, and clear of the ground and
// the tree crowns of sampled worlds (forest and steep terrain included).
#include "spanbench/sim/flight_sampler.hpp"

#include <gtest/gtest.h>

#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/sampler.hpp"

namespace spanbench::sim {
namespace {

FlightConfig TwoSpans() {
    FlightConfig base;
    base.first_tower = 0;
    base.last_tower = 2;
    base.faults.dropout_rate = 0.02;
    return base;
}

TEST(FlightSampler, PatternsNamesAndRanges) {
    for (FlightKind k : AllFlightKinds()) {
        FlightKind parsed = FlightKind::kBeside;
        ASSERT_TRUE(ParseFlightKind(FlightKindName(k), &parsed));
        EXPECT_EQ(parsed, k);
    }
    FlightKind unused;
    EXPECT_FALSE(ParseFlightKind("sideways", &unused));
    const worlds::World world = worlds::GenerateWorld(worlds::SampleWorldRecipe(1, 0));
    for (int i = 0; i < 4; ++i) {
        for (FlightKind k : AllFlightKinds()) {
            const FlightConfig f = SampleFlight(TwoSpans(), world, 4, i, k);
            EXPECT_EQ(f.first_tower, 0);  // the base's towers and faults are kept
            EXPECT_EQ(f.last_tower, 2);
            EXPECT_EQ(f.faults.dropout_rate, 0.02);
            EXPECT_GE(f.speed_kmh, 10.0);
            EXPECT_LE(f.speed_kmh, 60.0);
            EXPECT_GE(f.lateral_offset_m, k == FlightKind::kOverAxis ? 0.0 : 8.0);
            EXPECT_EQ(f.pattern == FlightPattern::kCorridor, k == FlightKind::kOverAxis);
            EXPECT_EQ(f.hover_at_towers_s > 0.0, k == FlightKind::kHover);
            if (k == FlightKind::kAbove || k == FlightKind::kOverAxis) {
                EXPECT_GE(f.height_offset_m, 4.0);
            }
            if (k == FlightKind::kBeside || k == FlightKind::kHover) {
                EXPECT_GE(std::abs(f.height_offset_m), 2.0);  // level flight is degenerate
            }
            const FlightConfig again = SampleFlight(TwoSpans(), world, 4, i, k);
            EXPECT_EQ(again.speed_kmh, f.speed_kmh);
            EXPECT_EQ(again.height_offset_m, f.height_offset_m);
            EXPECT_EQ(again.left_side, f.left_side);
        }
    }
}

// Below the wires in a forest or over steep ground, the drawn path is moved until it clears.
TEST(FlightSampler, PathsClearGroundAndCrowns) {
    int moved = 0;
    for (int w = 0; w < 6; ++w) {
        const worlds::World world = worlds::GenerateWorld(worlds::SampleWorldRecipe(2, w));
        for (FlightKind k : {FlightKind::kBelow, FlightKind::kBeside, FlightKind::kOverAxis}) {
            FlightConfig drawn = SampleFlight(TwoSpans(), world, 2, w, k, {-1e9, -1e9});
            const FlightConfig f = SampleFlight(TwoSpans(), world, 2, w, k);
            const FlightClearance c = MeasureClearance(f, world);
            EXPECT_GE(c.ground_m, 6.0) << world.recipe.name << " " << f.name;
            EXPECT_GE(c.tree_m, 5.0) << world.recipe.name << " " << f.name;
            moved += drawn.height_offset_m != f.height_offset_m ||
                     drawn.lateral_offset_m != f.lateral_offset_m;
        }
    }
    EXPECT_GT(moved, 0);  // some draws needed the move (low 110 kV spans, forest edges)
}

}  // namespace
}  // namespace spanbench::sim
