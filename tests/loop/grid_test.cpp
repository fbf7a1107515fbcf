// Experiments as grids: the cross product, its order and names, explicit runs as points, the
// shards' share of the points, and bad grids refused naming the key.
#include "spanbench/loop/grid.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/experiment.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

// An experiment file with `body` after the tiny experiment's basics (paths from the repo root).
ExperimentConfig Load(const std::string& body) {
    const fs::path file =
        fs::temp_directory_path() / ("spanbench_grid_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << "name: g\nsensor: configs/sensors/vlp16_single.yaml\n" << body;
    struct Remove {
        fs::path p;
        ~Remove() { fs::remove(p); }
    } remove{file};
    return LoadExperimentConfigFile(file.string());
}

std::vector<std::string> Names(const std::vector<GridPoint>& points) {
    std::vector<std::string> out;
    for (const GridPoint& p : points) out.push_back(p.name);
    return out;
}

TEST(ExperimentGrid, CrossProductInGridOrderNamedFromItsValues) {
    const ExperimentConfig c =
        Load("grid:\n  speed_kmh: [10, 20.5]\n  seed: [1, 2, 3]\n  map_content: [paper, full]\n");
    ASSERT_EQ(c.points.size(), 12u);  // 2 × 3 × 2
    // The first key slowest, the last fastest; 1-based indices in that order.
    EXPECT_EQ(c.points[0].name, "speed_kmh-10_seed-1_map_content-paper");
    EXPECT_EQ(c.points[1].name, "speed_kmh-10_seed-1_map_content-full");
    EXPECT_EQ(c.points[2].name, "speed_kmh-10_seed-2_map_content-paper");
    EXPECT_EQ(c.points[11].name, "speed_kmh-20.5_seed-3_map_content-full");
    std::set<std::string> unique;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const GridPoint& p = c.points[i];
        EXPECT_EQ(p.index, static_cast<int>(i) + 1);
        unique.insert(p.name);
        // Every combination once, each point's settings its values.
        const double speed = i < 6 ? 10.0 : 20.5;
        EXPECT_EQ(*p.settings.speed_kmh, speed) << p.name;
        EXPECT_EQ(*p.settings.seed, (i / 2) % 3 + 1) << p.name;
        EXPECT_EQ(*p.settings.map_content,
                  i % 2 ? localizer::MapContent::kFull : localizer::MapContent::kPaper);
        EXPECT_FALSE(p.settings.world || p.settings.frames || p.settings.missing_fraction);
        ASSERT_EQ(p.grid.size(), 3u);
        EXPECT_EQ(p.grid[1].key, "seed");
        EXPECT_TRUE(p.grid[1].number);
        EXPECT_FALSE(p.grid[2].number);
    }
    EXPECT_EQ(unique.size(), 12u);
}

TEST(ExperimentGrid, RunsAreExplicitPointsCrossedWithTheGrid) {
    // Without a grid, runs keep their names (and the results of the configs written before).
    const ExperimentConfig plain = Load(
        "runs:\n  - {name: fast, speed_kmh: 30}\n"
        "  - {name: slow, speed_kmh: 15, frames: 20, missing_fraction: 0.2}\n");
    EXPECT_EQ(Names(plain.points), (std::vector<std::string>{"fast", "slow"}));
    EXPECT_EQ(*plain.points[1].settings.frames, 20);
    EXPECT_EQ(*plain.points[1].settings.missing_fraction, 0.2);
    EXPECT_FALSE(plain.points[0].settings.missing_fraction);
    ASSERT_EQ(plain.points[0].grid.size(), 1u);
    EXPECT_EQ(plain.points[0].grid[0].key, "run");
    // Neither: refused (what is left of a file cut short ran one point with defaults).
    try {
        Load("");
        ADD_FAILURE() << "an experiment without runs: or grid: loaded";
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.key(), "runs");
    }
    // Both: every run with every grid value, runs outermost.
    const ExperimentConfig both = Load(
        "runs:\n  - {name: a, height_offset_m: -5}\n  - {name: b, lateral_offset_m: 30}\n"
        "grid:\n  seed: [4, 5]\n  map_missing_fraction: [0, 0.5]\n");
    EXPECT_EQ(Names(both.points),
              (std::vector<std::string>{
                  "a_seed-4_map_missing_fraction-0", "a_seed-4_map_missing_fraction-0.5",
                  "a_seed-5_map_missing_fraction-0", "a_seed-5_map_missing_fraction-0.5",
                  "b_seed-4_map_missing_fraction-0", "b_seed-4_map_missing_fraction-0.5",
                  "b_seed-5_map_missing_fraction-0", "b_seed-5_map_missing_fraction-0.5"}));
    EXPECT_EQ(*both.points[3].settings.height_offset_m, -5.0);
    EXPECT_EQ(*both.points[3].settings.map_missing_fraction, 0.5);
    EXPECT_EQ(*both.points[7].settings.lateral_offset_m, 30.0);
    EXPECT_FALSE(both.points[7].settings.height_offset_m);
}

TEST(ExperimentGrid, WorldsAreNamedByTheirPresetAndFramesTakeMinusOne) {
    const ExperimentConfig c = Load(
        "grid:\n  world: [worlds/presets/default.yaml, worlds/presets/hard.yaml]\n"
        "  frames: [-1, 30]\n");
    EXPECT_EQ(Names(c.points),
              (std::vector<std::string>{"world-default_frames--1", "world-default_frames-30",
                                        "world-hard_frames--1", "world-hard_frames-30"}));
    EXPECT_EQ(*c.points[2].settings.world, "worlds/presets/hard.yaml");
    EXPECT_EQ(*c.points[0].settings.frames, -1);
}

TEST(ExperimentGrid, ShardsTakeEveryNthPointAndTogetherAllOnce) {
    const ExperimentConfig c = Load("grid:\n  speed_kmh: [10, 20, 30, 40, 50]\n  seed: [1, 2]\n");
    const std::vector<GridPoint> first = ShardPoints(c.points, 1, 3);
    ASSERT_EQ(first.size(), 4u);  // points 1, 4, 7, 10
    EXPECT_EQ(first[1].index, 4);
    EXPECT_EQ(first[3].index, 10);
    std::multiset<int> all;
    for (int k = 1; k <= 3; ++k) {
        for (const GridPoint& p : ShardPoints(c.points, k, 3)) all.insert(p.index);
    }
    EXPECT_EQ(all.size(), c.points.size());
    for (int i = 1; i <= 10; ++i) EXPECT_EQ(all.count(i), 1u) << i;
    EXPECT_TRUE(ShardPoints(c.points, 12, 12).empty());
}

// The ConfigError's key and message for a bad experiment body.
std::pair<std::string, std::string> Error(const std::string& body) {
    try {
        Load(body);
    } catch (const config::ConfigError& e) {
        return {e.key(), e.what()};
    }
    return {"(no error)", ""};
}

TEST(ExperimentGrid, BadGridsAreConfigErrorsNamingTheKey) {
    EXPECT_EQ(Error("grid:\n  speed: [10, 20]\n").first, "grid.speed");
    EXPECT_NE(Error("grid:\n  speed: [10, 20]\n").second.find("unknown grid key"),
              std::string::npos);
    EXPECT_EQ(Error("grid:\n  seed: []\n").first, "grid.seed");
    EXPECT_EQ(Error("grid:\n  seed: 3\n").first, "grid.seed");  // a list, not a scalar
    EXPECT_EQ(Error("grid:\n  speed_kmh: [10, 10]\n").first, "grid.speed_kmh");
    EXPECT_EQ(Error("grid:\n  speed_kmh: [10, 10.0000001]\n").first, "grid.speed_kmh");  // one name
    EXPECT_EQ(Error("grid:\n  speed_kmh: [10, 90]\n").first, "grid.speed_kmh");
    EXPECT_EQ(Error("grid:\n  missing_fraction: [1.0]\n").first, "grid.missing_fraction");
    EXPECT_EQ(Error("grid:\n  seed: [-1]\n").first, "grid.seed");
    EXPECT_EQ(Error("grid:\n  map_content: [paper, tiny]\n").first, "grid.map_content");
    EXPECT_EQ(Error("grid:\n  lateral_offset_m: [2]\n").first, "grid.lateral_offset_m");
    EXPECT_EQ(Error("grid:\n  frames: [1]\n").first, "grid.frames");
    EXPECT_EQ(Error("grid:\n  world: [worlds/presets/nope.yaml]\n").first, "grid.world");
    // Duplicate names: two runs of one name; a key set by a run and by the grid.
    EXPECT_EQ(Error("runs:\n  - {name: a}\n  - {name: a}\n").first, "runs[1].name");
    EXPECT_EQ(Error("runs:\n  - {name: a, seed: 1}\ngrid:\n  seed: [1, 2]\n").first, "grid.seed");
    EXPECT_EQ(Error("runs:\n  - {name: a, speed: 3}\n").first, "runs[0].speed");
    // Sampled worlds and flights, conditions files, start holds.
    EXPECT_EQ(Error("grid:\n  world_sample: [-1]\n").first, "grid.world_sample");
    EXPECT_EQ(Error("grid:\n  flight_pattern: [sideways]\n").first, "grid.flight_pattern");
    EXPECT_EQ(Error("grid:\n  conditions: [configs/conditions/nope.yaml]\n").first,
              "grid.conditions");
    EXPECT_EQ(Error("grid:\n  start_hold_s: [-2]\n").first, "grid.start_hold_s");
    EXPECT_EQ(Error("runs:\n  - {name: a, world: worlds/presets/default.yaml}\n"
                    "grid:\n  world_sample: [0]\n")
                  .first,
              "world_sample");
    // No `runs:` list that runs nothing; no run named like the experiment's own folders.
    EXPECT_EQ(Error("runs: []\n").first, "runs");
    for (const char* name : {"map", "world", "world_x", "map_y", ".hidden", "a/b"}) {
        EXPECT_EQ(Error(std::string("runs:\n  - {name: '") + name + "'}\n").first, "runs[0].name")
            << name;
    }
    EXPECT_EQ(Error("map_noise: gaussian\n").first, "map_noise");
    EXPECT_EQ(Error("map_survey:\n  correlation_s: 0\n").first, "map_survey.correlation_s");
    EXPECT_EQ(Error("map_noise_deg: 1e300\n").first, "map_noise_deg");
}

TEST(ExperimentGrid, SampledWorldsAndFlightPatternsAreAxes) {
    const ExperimentConfig c = Load(
        "world_sample_seed: 9\n"
        "grid:\n  world_sample: [0, 3]\n  flight_pattern: [beside, over_axis]\n"
        "  conditions: [configs/conditions/ideal.yaml, configs/conditions/default.yaml]\n");
    ASSERT_EQ(c.points.size(), 8u);
    EXPECT_EQ(c.world_sample_seed, 9u);
    EXPECT_EQ(c.points[0].name, "world_sample-0_flight_pattern-beside_conditions-ideal");
    EXPECT_EQ(*c.points[7].settings.world_sample, 3);
    EXPECT_EQ(*c.points[7].settings.flight_pattern, "over_axis");
    EXPECT_EQ(*c.points[7].settings.conditions, "configs/conditions/default.yaml");
}

TEST(ExperimentGrid, RealisticConditionsAndASurveyMapByDefault) {
    const ExperimentConfig c = Load("runs:\n  - {name: a}\n");
    EXPECT_EQ(c.conditions, "configs/conditions/default.yaml");
    EXPECT_EQ(c.map_noise.model, MapNoiseModel::kSurvey);
    const ExperimentConfig iid =
        Load("map_noise: iid\nmap_survey:\n  vertical_sigma_m: 0.1\nruns:\n  - {name: a}\n");
    EXPECT_EQ(iid.map_noise.model, MapNoiseModel::kIid);
    EXPECT_EQ(iid.map_noise.vertical_sigma_m, 0.1);
}

TEST(ExperimentGrid, AGridTooLargeIsRefusedBeforeItIsExpanded) {
    // Six axes of 40 values: 4.1e9 points, refused at once (no point is built).
    std::string body = "grid:\n";
    for (const char* key : {"speed_kmh", "height_offset_m", "lateral_offset_m", "missing_fraction",
                            "map_missing_fraction", "seed"}) {
        body += std::string("  ") + key + ": [";
        for (int i = 0; i < 40; ++i) {
            const double x = std::string(key) == "speed_kmh"                         ? 10 + i
                             : std::string(key) == "lateral_offset_m"                ? 10 + i
                             : std::string(key).find("missing") != std::string::npos ? 0.01 * i
                                                                                     : i;
            char text[32];
            std::snprintf(text, sizeof(text), "%g", x);
            body += (i ? ", " : "") + std::string(text);
        }
        body += "]\n";
    }
    const auto start = std::chrono::steady_clock::now();
    const auto [key, what] = Error(body);
    EXPECT_EQ(key, "grid");
    EXPECT_NE(what.find("4096000000"), std::string::npos) << what;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    // Explicitly: the limit is a parameter.
    EXPECT_THROW(ExpandGrid({}, {{"seed", {{"seed", "1", true}, {"seed", "2", true}}}}, 1),
                 GridError);
    EXPECT_EQ(ExpandGrid({}, {{"seed", {{"seed", "1", true}, {"seed", "2", true}}}}, 2).size(), 2u);
}

TEST(ExperimentGrid, ShippedExperimentsLoad) {
    for (const auto& e : fs::directory_iterator("configs/experiments")) {
        EXPECT_NO_THROW(LoadExperimentConfigFile(e.path().string())) << e.path();
    }
    // The speed sweep: every speed with every seed, over the whole tower 0-2 pass.
    const ExperimentConfig sweep = LoadExperimentConfigFile("configs/experiments/speed_sweep.yaml");
    ASSERT_EQ(sweep.points.size(), 25u);
    EXPECT_EQ(sweep.points[0].name, "speed_kmh-10_seed-1");
    EXPECT_EQ(sweep.points[24].name, "speed_kmh-50_seed-5");
    EXPECT_EQ(sweep.frames, -1);
}

}  // namespace
}  // namespace spanbench::loop
