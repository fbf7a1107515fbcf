// The world sampler: reproducible recipes that load and build, covering every axis of the
// recipe schema, strung at a physical tension, with trees outside the right of way.
#include "spanbench/worlds/sampler.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::worlds {
namespace {

namespace fs = std::filesystem;

TEST(WorldSampler, RecipesAreReproducibleFromSeedAndIndex) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(RecipeYaml(SampleWorldRecipe(5, i)), RecipeYaml(SampleWorldRecipe(5, i)));
    }
    EXPECT_NE(RecipeYaml(SampleWorldRecipe(5, 0)), RecipeYaml(SampleWorldRecipe(5, 1)));
    EXPECT_NE(RecipeYaml(SampleWorldRecipe(5, 0)), RecipeYaml(SampleWorldRecipe(6, 0)));
    EXPECT_EQ(SampleWorldRecipe(5, 7).name, "sample-5-007");
    EXPECT_THROW(SampleWorldRecipe(5, -1), std::invalid_argument);
}

// Written out, a drawn recipe loads as it was drawn and builds the same world.
TEST(WorldSampler, EveryDrawnRecipeLoadsAndBuilds) {
    const fs::path file =
        fs::temp_directory_path() / ("spanbench_sample_" + std::to_string(::getpid()) + ".yaml");
    for (int i = 0; i < 8; ++i) {
        const WorldRecipe drawn = SampleWorldRecipe(3, i);
        std::ofstream(file) << RecipeYaml(drawn);
        const WorldRecipe loaded = LoadWorldRecipeFile(file.string());
        EXPECT_EQ(RecipeYaml(loaded), RecipeYaml(drawn)) << drawn.name;
        const World a = GenerateWorld(drawn), b = GenerateWorld(loaded);
        ASSERT_EQ(a.wires.size(), b.wires.size());
        EXPECT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
    }
    fs::remove(file);
}

// 100 draws cover every class of every axis of the schema.
TEST(WorldSampler, OneHundredDrawsCoverTheSchema) {
    std::map<std::string, std::set<std::string>> seen;
    double shortest = 1e9, longest = 0.0;
    for (int i = 0; i < 100; ++i) {
        const SampledWorld s = SampleWorld(11, i);
        const WorldRecipe& r = s.recipe;
        seen["kv"].insert(std::to_string(r.voltage_kv));
        seen["layout"].insert(r.layout);
        seen["bundle"].insert(std::to_string(r.bundle));
        seen["shield"].insert(std::to_string(r.shield_wires));
        seen["conductor"].insert(r.conductor);
        seen["turns"].insert(std::to_string(std::min<std::size_t>(r.turns.size(), 2)));
        seen["terrain"].insert(TerrainClassName(s.terrain));
        seen["vegetation"].insert(VegetationClassName(s.vegetation));
        shortest = std::min(shortest, r.span_m);
        longest = std::max(longest, r.span_m);
        EXPECT_GE(r.towers, 4);
        EXPECT_LE(r.towers, 6);
    }
    EXPECT_EQ(seen["kv"].size(), 3u);
    EXPECT_EQ(seen["layout"].size(), 3u);
    EXPECT_EQ(seen["bundle"].size(), 4u);
    EXPECT_EQ(seen["shield"].size(), 3u);
    EXPECT_EQ(seen["conductor"].size(), 3u);
    EXPECT_EQ(seen["turns"].size(), 3u);
    EXPECT_EQ(seen["terrain"].size(), 4u);
    EXPECT_EQ(seen["vegetation"].size(), 4u);
    EXPECT_LT(shortest, 200.0);
    EXPECT_GT(longest, 700.0);
}

// The conductor hangs at its everyday tension (catenary parameter H / (m g), so the sag grows
// with the square of the span), every span keeps its clearance, and no tree stands inside the
// right of way.
TEST(WorldSampler, ConductorsHangAtTheirTensionClearOfGroundAndTrees) {
    for (int i = 0; i < 6; ++i) {
        const SampledWorld s = SampleWorld(2, i);
        const World w = GenerateWorld(s.recipe);
        const ConductorType c = LookUpConductor(s.recipe.conductor);
        EXPECT_GE(s.everyday_tension_fraction, 0.15);
        EXPECT_LE(s.everyday_tension_fraction, 0.25);
        for (const Wire& wire : w.wires) {
            if (wire.label != Label::kConductor) continue;
            EXPECT_NEAR(wire.curve.a(), s.recipe.horizontal_tension_n / (c.mass_kg_per_m * 9.80665),
                        1e-6)
                << s.recipe.name;
            for (int k = 0; k <= 50; ++k) {
                const Eigen::Vector3d p = wire.curve.Point(wire.curve.length() * k / 50.0);
                EXPECT_GE(p.z() - w.terrain.Height(p.x(), p.y()), s.recipe.clearance_m - 0.05)
                    << s.recipe.name;
            }
        }
        for (const Tree& t : w.trees) {
            double nearest = 1e9;  // to any conductor, horizontally (a wire is straight in xy)
            for (const Wire& wire : w.wires) {
                const Eigen::Vector2d a = wire.curve.p0().head<2>(), b = wire.curve.p1().head<2>();
                const Eigen::Vector2d q = t.ground.head<2>();
                const double f = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
                nearest = std::min(nearest, (a + f * (b - a) - q).norm());
            }
            EXPECT_GT(nearest - t.crown_radius_m, 3.0) << s.recipe.name << " tree " << t.id;
        }
    }
}

}  // namespace
}  // namespace spanbench::worlds
