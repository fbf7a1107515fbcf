#include "spanbench/worlds/generator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::worlds {
namespace {

WorldRecipe Preset(const std::string& name) {
    return LoadWorldRecipeFile(std::string(SPANBENCH_SOURCE_DIR) + "/worlds/presets/" + name +
                               ".yaml");
}

std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string TempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("spanbench_test_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    return dir.string();
}

TEST(Generator, DefaultPresetIsA220kVDoubleCircuit) {
    const World w = GenerateWorld(Preset("default"));
    ASSERT_GE(w.towers.size(), 4u);
    ASSERT_LE(w.towers.size(), 5u);
    // 6 phases x 2 sub-conductors + 1 shield wire per span.
    EXPECT_EQ(w.wires.size(), (w.towers.size() - 1) * 13);
    for (std::size_t i = 0; i + 1 < w.towers.size(); ++i) {
        const double span = (w.towers[i + 1].base - w.towers[i].base).head<2>().norm();
        EXPECT_GE(span, 300.0);
        EXPECT_LE(span, 450.0);
    }
    int tension = 0;
    for (const Tower& t : w.towers) tension += t.tension;
    EXPECT_EQ(tension, 3);  // two dead ends and the angle tower
    // Triangle budget: thousands per tower, not millions.
    std::size_t tower_tris = 0;
    for (Label l : w.mesh.labels) tower_tris += (l == Label::kTower || l == Label::kInsulator);
    EXPECT_GT(tower_tris / w.towers.size(), 1000u);
    EXPECT_LT(tower_tris / w.towers.size(), 20000u);
    EXPECT_EQ(w.zones.size(), 2 * w.towers.size() - 1);
}

TEST(Generator, EveryConductorEndsOnAnInsulatorAttachment) {
    for (const char* preset : {"default", "hard"}) {
        const World w = GenerateWorld(Preset(preset));
        const double ins = w.recipe.insulator_length_m;
        for (const Wire& wire : w.wires) {
            for (int end = 0; end < 2; ++end) {
                const Tower& t = w.towers[wire.span + end];
                const Eigen::Vector3d p = end == 0 ? wire.curve.p0() : wire.curve.p1();
                bool found = false;
                for (const Attachment& a : t.attachments) {
                    if (a.phase != wire.phase || a.sub != wire.sub || a.side != 1 - end) continue;
                    if ((a.point - p).norm() > 1e-9) continue;
                    found = true;
                    if (wire.phase >= 0) {
                        // The clamp sits on the string end, within half a bundle of it.
                        const double from_top = (a.point - a.string_top).norm();
                        EXPECT_NEAR(from_top, ins, w.recipe.bundle_spacing_m) << preset;
                        if (!t.tension) {
                            EXPECT_NEAR(a.string_top.z() - a.point.z(), ins,
                                        w.recipe.bundle_spacing_m);
                        }
                    }
                }
                EXPECT_TRUE(found) << preset << " wire " << wire.id << " end " << end;
            }
        }
    }
}

TEST(Generator, ClearanceRespected) {
    for (const char* preset : {"default", "hard"}) {
        const World w = GenerateWorld(Preset(preset));
        for (const Wire& wire : w.wires) {
            for (int i = 0; i <= 200; ++i) {
                const Eigen::Vector3d p = wire.curve.Point(wire.curve.length() * i / 200);
                EXPECT_GE(p.z() - w.terrain.Height(p.x(), p.y()), w.recipe.clearance_m - 0.05)
                    << preset << " wire " << wire.id;
            }
        }
    }
}

TEST(Generator, RaisesOrRefusesWhenClearanceIsShort) {
    WorldRecipe r = Preset("default");
    r.sag_ratio = 0.06;  // deep sag: the low point comes near the ground
    r.tower_height_m = 40.0;
    r.max_extension_m = 30.0;
    const World raised = GenerateWorld(r);
    double ext = 0.0;
    for (const Tower& t : raised.towers) ext = std::max(ext, t.extension_m);
    EXPECT_GT(ext, 0.0);
    r.clearance_policy = "refuse";
    try {
        GenerateWorld(r);
        FAIL() << "expected a GenerationError";
    } catch (const GenerationError& e) {
        EXPECT_NE(std::string(e.what()).find("ground clearance"), std::string::npos);
    }
}

TEST(Generator, SameSeedIsByteIdenticalOtherSeedDiffers) {
    const WorldRecipe r = Preset("default");
    const std::string a = TempDir("a"), b = TempDir("b"), c = TempDir("c");
    SaveWorld(GenerateWorld(r), a);
    SaveWorld(GenerateWorld(r), b);
    WorldRecipe other = r;
    other.seed = r.seed + 1;
    const World wc = GenerateWorld(other);
    SaveWorld(wc, c);
    EXPECT_EQ(Slurp(a + "/world.yaml"), Slurp(b + "/world.yaml"));
    EXPECT_EQ(Slurp(a + "/world.ply"), Slurp(b + "/world.ply"));
    EXPECT_NE(Slurp(a + "/world.ply"), Slurp(c + "/world.ply"));
    const World wa = GenerateWorld(r);
    EXPECT_NE(wa.terrain.z, wc.terrain.z);
    for (const auto& d : {a, b, c}) std::filesystem::remove_all(d);
}

TEST(Generator, LoadWorldRoundTripsExactly) {
    const World w = GenerateWorld(Preset("hard"));
    const std::string dir = TempDir("roundtrip");
    SaveWorld(w, dir);
    const World back = LoadWorld(dir);
    ASSERT_EQ(back.wires.size(), w.wires.size());
    for (std::size_t i = 0; i < w.wires.size(); ++i) {
        EXPECT_EQ(back.wires[i].curve.a(), w.wires[i].curve.a());
        EXPECT_EQ(back.wires[i].curve.p0(), w.wires[i].curve.p0());
    }
    EXPECT_EQ(back.mesh.vertices, w.mesh.vertices);
    // A key SaveWorld never writes is refused, naming it (file, line, key).
    std::ofstream(dir + "/world.yaml", std::ios::app) << "wind_mps: 5\n";
    try {
        LoadWorld(dir);
        ADD_FAILURE() << "an unknown key was accepted";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.key(), "wind_mps");
        EXPECT_GT(e.line(), 1);
    }
    std::filesystem::remove_all(dir);
}

TEST(Generator, ZonesFollowTheCorridor) {
    const World w = GenerateWorld(Preset("default"));
    const Eigen::Vector2d t1 = w.towers[1].base.head<2>();
    EXPECT_EQ(w.ZoneAt(t1).kind, Zone::Kind::kTower);
    EXPECT_EQ(w.ZoneAt(t1).index, 1);
    const Eigen::Vector2d mid = 0.5 * (t1 + w.towers[2].base.head<2>());
    EXPECT_EQ(w.ZoneAt(mid).kind, Zone::Kind::kSpan);
    EXPECT_EQ(w.ZoneAt(mid).index, 1);
    EXPECT_NEAR(w.Chainage(t1), (t1 - w.towers[0].base.head<2>()).norm(), 1e-9);
}

TEST(Terrain, HeightMatchesTheTriangulation) {
    const World w = GenerateWorld(Preset("default"));
    const Terrain& t = w.terrain;
    // At grid nodes the surface equals the node heights; on a diagonal it is linear.
    EXPECT_DOUBLE_EQ(t.Height(t.origin.x() + 3 * t.cell_m, t.origin.y() + 5 * t.cell_m),
                     t.Node(3, 5));
    const double x = t.origin.x() + 10.5 * t.cell_m, y = t.origin.y() + 7.5 * t.cell_m;
    EXPECT_NEAR(t.Height(x, y), 0.5 * (t.Node(10, 7) + t.Node(11, 8)), 1e-9);
}

}  // namespace
}  // namespace spanbench::worlds
