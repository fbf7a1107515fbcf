// Prior map: wire/tower separation on a synthetic corridor, per-wire reconstruction, bridging
// of a missing section, compact storage, and an exact save/load round trip.
#include "spanbench/localizer/map_builder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "corridor.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/map_io.hpp"

namespace spanbench::localizer {
namespace {

TEST(MapBuilder, SeparatesWiresFromTowersAndTerrain) {
    const test::Corridor c = test::MakeCorridor(1);
    const MapBuildResult r = BuildPriorMap(c.points, MapBuildConfig{});
    const SeparationScore s = ScoreSeparation(r.is_wire, c.is_wire);
    RecordProperty("precision", std::to_string(s.precision));
    RecordProperty("recall", std::to_string(s.recall));
    EXPECT_GE(s.precision, 0.95);
    EXPECT_GE(s.recall, 0.95);
    EXPECT_EQ(r.map.wires.size(), c.wires.size());  // one per conductor and span
    for (const WireModel& w : r.map.wires) {
        EXPECT_LE(w.bytes(), 120);
        EXPECT_GE(w.bytes(), 64);
        EXPECT_LT(w.fit_error_m, 0.1);
    }
    EXPECT_GT(r.raw_wire_bytes, 100u * 120u * r.map.wires.size());
}

TEST(MapBuilder, ReconstructionBridgesTheMissingSection) {
    const test::Corridor c = test::MakeCorridor(2);
    const MapBuildResult r = BuildPriorMap(c.points, MapBuildConfig{});
    const test::CorridorWire& truth = c.wires[0];
    // The reconstructed wire nearest to the gap's true mid point.
    const Eigen::Vector3d mid(truth.x, 0.5 * (c.gap_lo + c.gap_hi),
                              truth.Z(0.5 * (c.gap_lo + c.gap_hi)));
    const WireModel* best = nullptr;
    double best_d = 1e9;
    for (const WireModel& w : r.map.wires) {
        const double y = RotateToWirePlane(w.yaw(), mid.head<2>()).y();
        if (y < w.curve_a.x() || y > w.curve_b.x()) continue;
        const double d = (w.PointAt(y) - mid).norm();
        if (d < best_d) best_d = d, best = &w;
    }
    ASSERT_NE(best, nullptr);
    double max_err = 0.0;
    for (double y = c.gap_lo; y <= c.gap_hi; y += 1.0) {
        const Eigen::Vector3d p(truth.x, y, truth.Z(y));
        const double yr = RotateToWirePlane(best->yaw(), p.head<2>()).y();
        max_err = std::max(max_err, (best->PointAt(yr) - p).norm());
    }
    RecordProperty("bridged_max_error_m", std::to_string(max_err));
    EXPECT_LT(max_err, 0.1);  // E_T of Sec. V
}

// A loose piece of a wire with the wrong sag (a = 300 m, 60 m long) in mid-span: fitted, but
// it hangs from no tower, so it is a fragment, not a conductor.
TEST(MapBuilder, RejectsFragmentsThatHangFromNoTower) {
    test::Corridor c = test::MakeCorridor(4);
    const std::size_t before = BuildPriorMap(c.points, MapBuildConfig{}).map.wires.size();
    const test::CorridorWire loose{0.0, 25.0, 170.0, 230.0, 300.0};
    for (double y = loose.y0; y < loose.y1; y += 0.25) {
        c.points.emplace_back(float(loose.x), float(y), float(loose.Z(y)));
        c.is_wire.push_back(1);
    }
    const MapBuildResult r = BuildPriorMap(c.points, MapBuildConfig{});
    EXPECT_EQ(r.map.wires.size(), before);
    EXPECT_EQ(r.map.wires.size(), c.wires.size());
    EXPECT_GE(r.rejected_fragments, 1);
    for (const WireModel& w : r.map.wires) EXPECT_GT(std::abs(w.Lateral()), 3.0);
}

// paper: the towers' points without ground (Sec. III); full: everything that is not a wire.
TEST(MapBuilder, PaperContentKeepsTowersOnly) {
    const test::Corridor c = test::MakeCorridor(5);
    MapBuildConfig paper;
    paper.content = MapContent::kPaper;
    const MapBuildResult full = BuildPriorMap(c.points, MapBuildConfig{});
    const MapBuildResult r = BuildPriorMap(c.points, paper);
    EXPECT_EQ(r.map.content, MapContent::kPaper);
    EXPECT_EQ(r.map.wires.size(), full.map.wires.size());
    for (float y : {0.0f, 400.0f, 800.0f}) {  // every tower of the corridor in a 40 m box
        bool boxed = false;
        for (const TowerBox& b : r.map.tower_boxes) {
            boxed = boxed || (b.min.y() <= y && b.max.y() >= y && b.max.z() - b.min.z() > 35.0f);
        }
        EXPECT_TRUE(boxed) << y;
    }
    for (const TowerBox& b : r.map.tower_boxes) EXPECT_LT(b.max.x() - b.min.x(), 20.0f);
    EXPECT_LT(r.map.towers.size(), full.map.towers.size() / 2);
    for (const Eigen::Vector3f& p : r.map.towers) {
        EXPECT_LE(std::abs(p.x()), 10.0f);  // tower body and arms: no ground around them
        EXPECT_GT(p.z() - 0.01f * p.y() - 0.3f * std::sin(p.x() / 7.0f), 0.2f);
    }
}

// One pass for both contents writes the same maps, byte for byte, as a pass per content.
TEST(MapBuilder, OnePassPerContentEqualsSeparateBuilds) {
    const test::Corridor c = test::MakeCorridor(5);
    MapBuildConfig config;
    const std::vector<MapBuildResult> both =
        BuildPriorMaps(c.points, config, {MapContent::kPaper, MapContent::kFull});
    ASSERT_EQ(both.size(), 2u);
    const std::string dir = ::testing::TempDir() + "/one_pass";
    const auto bytes = [](const std::string& file) {
        std::ifstream in(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    for (int k = 0; k < 2; ++k) {
        config.content = k == 0 ? MapContent::kPaper : MapContent::kFull;
        const MapBuildResult alone = BuildPriorMap(c.points, config);
        EXPECT_EQ(both[k].map.content, config.content);
        EXPECT_EQ(both[k].is_wire, alone.is_wire);
        std::filesystem::remove_all(dir);
        SaveMap(alone.map, dir + "/alone");
        SaveMap(both[k].map, dir + "/both");
        for (const char* f : {"map.yaml", "towers.pcd", "wires.pcd"}) {
            EXPECT_EQ(bytes(dir + "/alone/" + f), bytes(dir + "/both/" + f)) << f;
        }
    }
    EXPECT_LT(both[0].map.towers.size(), both[1].map.towers.size());
}

TEST(MapBuilder, SavesAndLoadsExactly) {
    const test::Corridor c = test::MakeCorridor(3);
    MapBuildConfig config;
    config.content = MapContent::kPaper;
    const MapBuildResult r = BuildPriorMap(c.points, config);
    ASSERT_FALSE(r.map.wires.empty());
    ASSERT_FALSE(r.map.tower_boxes.empty());
    const std::string dir = testing::TempDir() + "/spanbench_map_roundtrip";
    std::filesystem::remove_all(dir);
    SaveMap(r.map, dir);
    const PriorMap m = LoadMap(dir);
    ASSERT_EQ(m.wires.size(), r.map.wires.size());
    EXPECT_EQ(m.voxel_m, r.map.voxel_m);
    ASSERT_EQ(m.towers.size(), r.map.towers.size());
    for (std::size_t i = 0; i < m.towers.size(); ++i) EXPECT_EQ(m.towers[i], r.map.towers[i]);
    EXPECT_EQ(m.content, MapContent::kPaper);
    ASSERT_EQ(m.tower_boxes.size(), r.map.tower_boxes.size());
    for (std::size_t i = 0; i < m.tower_boxes.size(); ++i) {
        EXPECT_EQ(m.tower_boxes[i].min, r.map.tower_boxes[i].min);
        EXPECT_EQ(m.tower_boxes[i].max, r.map.tower_boxes[i].max);
    }
    for (std::size_t i = 0; i < m.wires.size(); ++i) {
        const WireModel &a = m.wires[i], &b = r.map.wires[i];
        EXPECT_EQ(a.coefficients, b.coefficients);
        EXPECT_EQ(a.end_a, b.end_a);
        EXPECT_EQ(a.end_b, b.end_b);
        EXPECT_EQ(a.curve_a, b.curve_a);
        EXPECT_EQ(a.curve_b, b.curve_b);
        EXPECT_EQ(a.fit_error_m, b.fit_error_m);
    }
}

TEST(MapBuilder, LoadRejectsBadMapWithFileLineKey) {
    const std::string dir = testing::TempDir() + "/spanbench_map_bad";
    std::filesystem::create_directories(dir);
    PriorMap m;
    WireModel w;
    w.coefficients = {1, 2, 3};
    w.end_b = Eigen::Vector3f(0, 100, 0);
    w.curve_b = Eigen::Vector2f(100, 0);
    m.wires.push_back(w);
    SaveMap(m, dir);
    {
        std::ifstream in(dir + "/map.yaml");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        text.replace(text.find("bytes: 64"), 9, "bytes: 99");
        std::ofstream(dir + "/map.yaml") << text;
    }
    try {
        LoadMap(dir);
        FAIL() << "expected a ConfigError";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.key(), "wires[0].bytes");
        EXPECT_GT(e.line(), 1);
    }
}

TEST(MapBuilder, LoadRejectsUnknownContent) {
    const std::string dir = testing::TempDir() + "/spanbench_map_bad_content";
    std::filesystem::create_directories(dir);
    SaveMap(PriorMap{}, dir);
    {
        std::ifstream in(dir + "/map.yaml");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        text.replace(text.find("content: full"), 13, "content: most");
        std::ofstream(dir + "/map.yaml") << text;
    }
    try {
        LoadMap(dir);
        FAIL() << "expected a ConfigError";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.key(), "content");
    }
    config::Reader r = config::Reader::FromString("content: paper\n", "m.yaml");
    EXPECT_EQ(LoadMapBuildConfig(r).content, MapContent::kPaper);
    config::Reader bad = config::Reader::FromString("content: towers\n", "m.yaml");
    EXPECT_THROW(LoadMapBuildConfig(bad), config::ConfigError);
}

TEST(MapBuilder, UnknownConfigKeyIsAnError) {
    config::Reader r =
        config::Reader::FromString("min_wire_height_m: 3\nmin_wire_hieght_m: 4\n", "m.yaml");
    try {
        LoadMapBuildConfig(r);
        FAIL();
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.key(), "min_wire_hieght_m");
    }
}

}  // namespace
}  // namespace spanbench::localizer
