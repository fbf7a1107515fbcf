// The map's two clouds: `towers` never holds a mapped wire's point, `full` keeps those apart in
// `wire_points`, registration carries every wire once, and the split survives save/load (old
// /1 full maps, which mixed them, are refused).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "corridor.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/localizer/map_io.hpp"

namespace spanbench::localizer {
namespace {

// Distance of p from the nearest true conductor of the corridor (each hangs in x = const).
double ToNearestWire(const test::Corridor& c, const Eigen::Vector3f& p) {
    double best = 1e9;
    for (const test::CorridorWire& w : c.wires) {
        if (p.y() < w.y0 || p.y() > w.y1) continue;
        best = std::min(best, std::hypot(p.x() - w.x, p.z() - w.Z(p.y())));
    }
    return best;
}

TEST(MapNonWireCloud, FullMapKeepsTheWirePointsApart) {
    const test::Corridor c = test::MakeCorridor(5);
    const MapBuildResult r = BuildPriorMap(c.points, MapBuildConfig{});
    ASSERT_EQ(r.map.content, MapContent::kFull);
    ASSERT_FALSE(r.map.wires.empty());
    ASSERT_FALSE(r.map.wire_points.empty());
    int on_wire = 0;  // in the spans (the conductors end in the towers' arms: steel there)
    for (const Eigen::Vector3f& p : r.map.towers) {
        const float to_tower =
            std::min({std::abs(p.y()), std::abs(p.y() - 400.0f), std::abs(p.y() - 800.0f)});
        on_wire += to_tower > 10.0f && ToNearestWire(c, p) < 0.15;
    }
    EXPECT_EQ(on_wire, 0);  // no mapped wire's point in the non-wire cloud
    for (const Eigen::Vector3f& p : r.map.wire_points) EXPECT_LT(ToNearestWire(c, p), 0.3) << p;
    MapBuildConfig paper;
    paper.content = MapContent::kPaper;
    EXPECT_TRUE(BuildPriorMap(c.points, paper).map.wire_points.empty());
}

// Registration's cloud: the full map's raw wire points replace the sampled curves (each wire
// once); the paper map, without raw points, carries the curves.
TEST(MapNonWireCloud, RegistrationCloudCarriesEachWireOnce) {
    const test::Corridor c = test::MakeCorridor(5);
    const MapBuildResult full = BuildPriorMap(c.points, MapBuildConfig{});
    EXPECT_EQ(full.map.Cloud(0.5).size(), full.map.towers.size() + full.map.wire_points.size());
    PriorMap paper = full.map;
    paper.wire_points.clear();
    std::size_t samples = 0;
    for (const WireModel& w : paper.wires) samples += w.Sample(0.5).size();
    EXPECT_EQ(paper.Cloud(0.5).size(), paper.towers.size() + samples);
}

std::string Slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string LoadError(const std::string& dir) {
    try {
        LoadMap(dir);
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(MapNonWireCloud, SavesAndLoadsBothCloudsAndRefusesOldFullMaps) {
    const test::Corridor c = test::MakeCorridor(3);
    const MapBuildResult r = BuildPriorMap(c.points, MapBuildConfig{});
    const std::string dir = testing::TempDir() + "/spanbench_map_clouds";
    std::filesystem::remove_all(dir);
    SaveMap(r.map, dir);
    const PriorMap m = LoadMap(dir);
    EXPECT_EQ(m.towers, r.map.towers);
    EXPECT_EQ(m.wire_points, r.map.wire_points);
    const std::string yaml = Slurp(dir + "/map.yaml");
    const auto put = [&](const std::string& from, const std::string& to) {
        std::string y = yaml;
        y.replace(y.find(from), from.size(), to);
        std::ofstream(dir + "/map.yaml") << y;
    };
    // A /1 full map mixed the wire points into towers.pcd: refused, naming the schema.
    put("schema: spanbench.map/2", "schema: spanbench.map/1");
    const std::string old = LoadError(dir);
    EXPECT_NE(old.find("schema"), std::string::npos) << old;
    EXPECT_NE(old.find("rebuild"), std::string::npos) << old;
    put("wire_cloud_points: " + std::to_string(m.wire_points.size()), "wire_cloud_points: 1");
    EXPECT_NE(LoadError(dir).find("wire_cloud_points"), std::string::npos);
    // A /1 paper map (never any wire point in towers.pcd) still reads.
    PriorMap paper = r.map;
    paper.content = MapContent::kPaper;
    paper.wire_points.clear();
    std::filesystem::remove_all(dir);
    SaveMap(paper, dir);
    EXPECT_FALSE(std::filesystem::exists(dir + "/wires.pcd"));
    std::string y = Slurp(dir + "/map.yaml");
    y.replace(y.find("map/2"), 5, "map/1");
    std::ofstream(dir + "/map.yaml") << y;
    EXPECT_EQ(LoadError(dir), "");
    EXPECT_EQ(LoadMap(dir).towers, paper.towers);
}

}  // namespace
}  // namespace spanbench::localizer
