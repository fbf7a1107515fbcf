// report.md's distribution over grid points: the quantiles against values worked by hand with
// linear interpolation between order statistics, and the table on hand-made run entries
// (counts, the "within 0.5 m, never lost" tally, the worst point named first).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "report_distribution.hpp"

namespace spanbench::loop {
namespace {

TEST(Distribution, QuantilesInterpolateBetweenOrderStatistics) {
    // 1..11 unsorted: h = p·10, so the median is 6, the 90th 10, the 95th 10.5.
    const Quantiles q = QuantilesOf({11, 3, 7, 1, 5, 9, 2, 4, 6, 8, 10});
    EXPECT_EQ(q.count, 11);
    EXPECT_DOUBLE_EQ(q.median, 6.0);
    EXPECT_DOUBLE_EQ(q.p90, 10.0);
    EXPECT_DOUBLE_EQ(q.p95, 10.5);
    EXPECT_DOUBLE_EQ(q.worst, 11.0);
    // Four values: h(0.5) = 1.5 → 2.5; h(0.9) = 2.7 → 3 + 0.7·(40 − 3) = 28.9.
    const Quantiles f = QuantilesOf({40, 1, 3, 2});
    EXPECT_DOUBLE_EQ(f.median, 2.5);
    EXPECT_NEAR(f.p90, 28.9, 1e-12);
    EXPECT_NEAR(f.p95, 3 + 0.85 * 37, 1e-12);
}

TEST(Distribution, NonFiniteValuesAreLeftOutAndNoneGiveNaN) {
    const Quantiles q = QuantilesOf({NAN, 2.0, INFINITY, 4.0});
    EXPECT_EQ(q.count, 2);
    EXPECT_DOUBLE_EQ(q.median, 3.0);
    EXPECT_DOUBLE_EQ(q.worst, 4.0);
    const Quantiles e = QuantilesOf({NAN});
    EXPECT_EQ(e.count, 0);
    EXPECT_TRUE(std::isnan(e.median));
    EXPECT_TRUE(std::isnan(e.worst));
}

YAML::Node Entry(const std::string& name, double ate, int lost) {
    std::ostringstream s;
    s << "{name: " << name << ", methods: {m: {ate_m: {all: {mean: " << ate
      << "}}, lost_frames: " << lost << ", bound_ratio: 2.0"
      << (lost ? ", track_loss: {zone: S0, distance_m: 120, cause: lateral drift, status: ok}" : "")
      << "}}}";
    return YAML::Load(s.str());
}

TEST(Distribution, TableCountsGoodPointsAndNamesTheWorstFirst) {
    const std::vector<YAML::Node> runs = {Entry("a", 0.2, 0), Entry("b", 0.4, 0),
                                          Entry("c", 0.3, 3), Entry("d", 9.0, 40)};
    std::ostringstream o;
    DistributionTable(o, runs, {0.99, 0.95, 0.5});
    const std::string md = o.str();
    EXPECT_NE(md.find("over the 4 grid points"), std::string::npos) << md;
    EXPECT_NE(md.find("| 2 of 4 |"), std::string::npos) << md;  // a and b; c was lost
    EXPECT_NE(md.find("worst 0.500"), std::string::npos) << md;
    const std::size_t worst = md.find("| m | d | 9 | 40 | S0 at 120 m, lateral drift, said ok |");
    ASSERT_NE(worst, std::string::npos) << md;
    EXPECT_LT(worst, md.find("| m | c |"));
    EXPECT_NE(md.find("| m | a | 0.2 | 0 | kept track |"), std::string::npos) << md;
}

TEST(Distribution, SmallGridsGetNoSection) {
    std::ostringstream o;
    DistributionTable(o, {Entry("a", 0.2, 0), Entry("b", 0.4, 0)}, {0.9});
    EXPECT_TRUE(o.str().empty());
}

}  // namespace
}  // namespace spanbench::loop
