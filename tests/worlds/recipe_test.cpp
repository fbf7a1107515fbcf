// Bad recipes: each class of error names file, line and key; the CLI exits 2 and writes nothing.
#include "spanbench/worlds/recipe.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "spanbench/common/config_reader.hpp"

namespace spanbench::worlds {
namespace {

struct BadCase {
    const char* name;
    const char* yaml;
    int line;
    const char* key;
    const char* what;
};

const BadCase kBad[] = {
    {"unknown_key", "towers: 4\nspan_m: 300\nspan_lenght: 2\n", 3, "span_lenght", "unknown key"},
    {"wrong_type", "towers: four\nspan_m: 300\n", 1, "towers", "wrong type"},
    {"missing", "span_m: 300\n", 1, "towers", "missing required"},
    {"negative_span", "towers: 4\nspan_m: -300\n", 2, "span_m", "out of range"},
    {"sag_ratio", "towers: 4\nspan_m: 300\nsag_ratio: 0.5\n", 3, "sag_ratio", "out of range"},
    {"zero_towers", "towers: 0\nspan_m: 300\n", 1, "towers", "out of range"},
    {"nested_unknown", "towers: 4\nspan_m: 300\nterrain:\n  cell_m: 4\n  octave: 3\n", 5,
     "terrain.octave", "unknown key"},
    {"bad_turn", "towers: 4\nspan_m: 300\nturns:\n  - {tower: 0, angle_deg: 10}\n", 4,
     "turns[0].tower", "out of range"},
    {"syntax", "towers: 4\nspan_m: [300\n", 3, "", "YAML syntax"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadRecipe : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRecipe, NamesFileLineAndKey) {
    const BadCase& c = GetParam();
    try {
        config::Reader r = config::Reader::FromString(c.yaml, "recipe.yaml");
        LoadWorldRecipe(r);
        FAIL() << "accepted a bad recipe";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.file(), "recipe.yaml");
        EXPECT_EQ(e.key(), c.key) << e.what();
        if (c.line > 0) {
            EXPECT_EQ(e.line(), c.line) << e.what();
        }
        EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Classes, BadRecipe, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadCase>& p) {
                             return std::string(p.param.name);
                         });

TEST(BadRecipeCli, ExitsTwoWithLineAndWritesNothing) {
    const auto tmp = std::filesystem::temp_directory_path() /
                     ("spanbench_bad_recipe_" + std::to_string(::getpid()));
    std::filesystem::remove_all(tmp);
    std::filesystem::create_directories(tmp);
    const auto recipe = tmp / "bad.yaml";
    std::ofstream(recipe) << "towers: 4\nspan_m: 300\nsag_ratio: 0.7\n";
    const auto out = tmp / "world";
    const std::string cmd = std::string(SPANBENCH_CLI) + " world --config " + recipe.string() +
                            " --out " + out.string() + " 2> " + (tmp / "err.txt").string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::ifstream err(tmp / "err.txt");
    std::string msg((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_NE(msg.find("bad.yaml:3: sag_ratio"), std::string::npos) << msg;
    EXPECT_FALSE(std::filesystem::exists(out));
    std::filesystem::remove_all(tmp);
}

TEST(RecipeCli, PresetWritesAWorld) {
    const auto out = std::filesystem::temp_directory_path() /
                     ("spanbench_cli_world_" + std::to_string(::getpid()));
    std::filesystem::remove_all(out);
    const std::string cmd = std::string(SPANBENCH_CLI) + " world --config " + SPANBENCH_SOURCE_DIR +
                            "/worlds/presets/default.yaml --out " + out.string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_TRUE(std::filesystem::exists(out / "world.yaml"));
    EXPECT_GT(std::filesystem::file_size(out / "world.ply"), 100000u);
    std::filesystem::remove_all(out);
}

// world --sample: the recipes, worlds and flights into one folder, each recipe loadable by
// world --config (the same world byte for byte); bad option combinations exit 2, writing nothing.
TEST(RecipeCli, SampleWritesRecipesWorldsAndFlights) {
    namespace fs = std::filesystem;
    const fs::path tmp =
        fs::temp_directory_path() / ("spanbench_sample_cli_" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const std::string cli = std::string(SPANBENCH_CLI) + " world ";
    const fs::path out = tmp / "samples";
    ASSERT_EQ(
        std::system((cli + "--sample 2 --seed 3 --flights 2 --flight " + SPANBENCH_SOURCE_DIR +
                     "/configs/flights/inspect_three_towers.yaml --out " + out.string() +
                     " > /dev/null")
                        .c_str()),
        0);
    EXPECT_TRUE(fs::exists(out / "samples.yaml"));
    for (const std::string idx : {"0", "1"}) {
        const std::string name = "sample-3-00" + idx;
        EXPECT_TRUE(fs::exists(out / name / "world.ply")) << name;
        EXPECT_TRUE(fs::exists(out / name / ("flight-beside-" + idx + ".yaml"))) << name;
        EXPECT_TRUE(fs::exists(out / name / ("flight-above-" + idx + ".yaml"))) << name;
        const fs::path again = tmp / (name + "_again");
        ASSERT_EQ(std::system((cli + "--config " + (out / name / "recipe.yaml").string() +
                               " --out " + again.string() + " > /dev/null")
                                  .c_str()),
                  0);
        std::ifstream a(out / name / "world.yaml"), b(again / "world.yaml");
        const std::string ta((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
        const std::string tb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
        EXPECT_EQ(ta, tb) << name;
    }
    for (const std::string bad : {"--sample 2 --flights 6 --out " + (tmp / "b1").string(),
                                  "--sample 2 --config x.yaml --out " + (tmp / "b2").string(),
                                  "--sample 0 --out " + (tmp / "b3").string()}) {
        const int status = std::system((cli + bad + " 2> /dev/null").c_str());
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 2) << bad;
    }
    EXPECT_FALSE(fs::exists(tmp / "b1"));
    fs::remove_all(tmp);
}

}  // namespace
}  // namespace spanbench::worlds
