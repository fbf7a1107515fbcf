// spanbench run over a grid end to end: points named from their values, seeds that change every
// random stream but the terrain, the summary over seeds, and shards merged into the unsharded
// report (spanbench run --shard K/N, spanbench merge).
#include <regex>

#include "cli_helpers.hpp"

namespace {

using namespace spanbench::test;

const char* kGrid = "tests/experiment/grid_tiny.yaml";

// The unsharded run of the tiny grid, shared by the tests of this suite.
class GridCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(TempDir("grid"));
        rc_ = Spanbench(std::string("run ") + kGrid + " --out " + (*dir_ / "full").string(),
                        *dir_ / "full.log");
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }
    void SetUp() override { ASSERT_EQ(rc_, 0) << Slurp(*dir_ / "full.log"); }
    static fs::path Full() { return *dir_ / "full"; }
    static fs::path* dir_;
    static int rc_;
};
fs::path* GridCli::dir_ = nullptr;
int GridCli::rc_ = -1;

const std::vector<std::string> kPoints = {"speed_kmh-15_seed-1", "speed_kmh-15_seed-2",
                                          "speed_kmh-30_seed-1", "speed_kmh-30_seed-2"};

// (ctest runs each test in its own process, so the checks of the one unsharded run share a test.)
void ExpectPointsNamedFromTheirValues(const fs::path& full) {
    const YAML::Node r = YAML::LoadFile((full / "report.json").string());
    ASSERT_EQ(r["runs"].size(), kPoints.size());
    for (std::size_t i = 0; i < kPoints.size(); ++i) {
        const YAML::Node run = r["runs"][i];
        EXPECT_EQ(run["name"].as<std::string>(), kPoints[i]);
        EXPECT_EQ(run["point"].as<int>(), static_cast<int>(i) + 1);
        EXPECT_EQ(run["grid"]["speed_kmh"].as<double>(), i < 2 ? 15.0 : 30.0);
        EXPECT_EQ(run["grid"]["seed"].as<int>(), static_cast<int>(i % 2) + 1);
        EXPECT_EQ(run["speed_kmh"].as<double>(), i < 2 ? 15.0 : 30.0);  // as flown
        // One world for all; a map per seed, shared by both speeds.
        EXPECT_EQ(run["world_dir"].as<std::string>(), "world");
        EXPECT_EQ(run["map_dir"].as<std::string>(), i % 2 ? "map_seed-2" : "map_seed-1");
        for (const char* f :
             {"groundtruth.tum", "estimate_imu_csm.tum", "estimate_ndt.tum", "run.json"}) {
            EXPECT_TRUE(fs::exists(full / kPoints[i] / f)) << kPoints[i] << "/" << f;
        }
    }
    ASSERT_EQ(r["maps"].size(), 2u);
    EXPECT_FALSE(fs::exists(full / "map"));
    EXPECT_TRUE(fs::exists(full / "map_seed-2/map.yaml"));
}

void ExpectSeedsChangeEveryRandomStreamButNeverTheTerrain(const fs::path& full,
                                                          const fs::path& dir) {
    for (const char* speed : {"speed_kmh-15", "speed_kmh-30"}) {
        const fs::path a = full / (std::string(speed) + "_seed-1");
        const fs::path b = full / (std::string(speed) + "_seed-2");
        // The same trajectory (the flight's path does not depend on the seed) ...
        EXPECT_EQ(Slurp(a / "groundtruth.tum"), Slurp(b / "groundtruth.tum")) << speed;
        // ... flown with other IMU noise and scans: other estimates.
        for (const char* m : {"estimate_imu_csm.tum", "estimate_ndt.tum"}) {
            EXPECT_NE(Slurp(a / m), Slurp(b / m)) << speed << " " << m;
        }
    }
    // The maps' pose noise and mapping flight follow the seed too.
    EXPECT_NE(Slurp(full / "map_seed-1/towers.pcd"), Slurp(full / "map_seed-2/towers.pcd"));
    // Seed 1 is the flight files' own seed (and the map noise's default): an experiment that
    // sets no seed flies point speed_kmh-15_seed-1 byte for byte, over the same terrain.
    const fs::path one = dir / "one.yaml";
    std::ofstream(one) << "name: one\nsensor: configs/sensors/vlp16_single.yaml\n"
                          "conditions: configs/conditions/ideal.yaml\n"
                          "mapping_frames: 100\nframes: 12\nsnapshot_frame: -1\n"
                          "methods: [imu_csm, ndt]\nruns:\n  - {name: a, speed_kmh: 15}\n";
    ASSERT_EQ(
        Spanbench("run " + one.string() + " --out " + (dir / "one").string(), dir / "one.log"), 0)
        << Slurp(dir / "one.log");
    for (const char* f : {"groundtruth.tum", "estimate_imu_csm.tum", "estimate_ndt.tum"}) {
        EXPECT_EQ(Slurp(dir / "one/a" / f), Slurp(full / kPoints[0] / f)) << f;
    }
    EXPECT_EQ(Slurp(dir / "one/map/towers.pcd"), Slurp(full / "map_seed-1/towers.pcd"));
    EXPECT_EQ(Slurp(dir / "one/world/world.yaml"), Slurp(full / "world/world.yaml"));
    EXPECT_EQ(Slurp(dir / "one/world/world.ply"), Slurp(full / "world/world.ply"));
}

void ExpectASummaryOfEachPointOverItsSeeds(const fs::path& full) {
    const YAML::Node r = YAML::LoadFile((full / "report.json").string());
    ASSERT_EQ(r["summary"].size(), 2u);
    const YAML::Node s = r["summary"][1];
    EXPECT_EQ(s["name"].as<std::string>(), "speed_kmh-30");
    EXPECT_FALSE(s["grid"]["seed"]);
    ASSERT_EQ(s["runs"].size(), 2u);
    EXPECT_EQ(s["runs"][1].as<std::string>(), kPoints[3]);
    // Mean and ci95 of the two seeds' numbers, recomputed here from the runs' entries.
    const double a = r["runs"][2]["methods"]["ndt"]["ate_m"]["all"]["mean"].as<double>();
    const double b = r["runs"][3]["methods"]["ndt"]["ate_m"]["all"]["mean"].as<double>();
    const YAML::Node mean = s["mean"]["methods"]["ndt"]["ate_m"]["all"]["mean"];
    const YAML::Node ci = s["ci95"]["methods"]["ndt"]["ate_m"]["all"]["mean"];
    EXPECT_NEAR(mean.as<double>(), (a + b) / 2, 1e-5 * (a + b));  // 6 significant digits
    // n = 2: s = |a − b|/√2, half-width t(0.975, 1)·s/√2 = 12.706·|a − b|/2.
    // (a, b and ci are printed with 6 significant digits.)
    EXPECT_NEAR(ci.as<double>(), 12.706204736 * std::abs(a - b) / 2,
                1e-5 * (std::abs(a - b) + std::abs(ci.as<double>())));
    EXPECT_TRUE(s["mean"]["bound"]["along_rms_m"]);
    EXPECT_FALSE(s["mean"]["methods"]["ndt"]["frame_ms"]);  // timings are not summarized
    const std::string md = Slurp(full / "report.md");
    EXPECT_NE(md.find("| speed_kmh-30 | 2 | ndt | "), std::string::npos) << md;
    EXPECT_NE(md.find(" ± "), std::string::npos);
    EXPECT_EQ(Slurp(full / "summary.csv").rfind("speed_kmh,missing_fraction,imu_csm_ate_m,", 0),
              0u);
}

TEST_F(GridCli, PointsSeedsAndTheSummaryOverSeeds) {
    ExpectPointsNamedFromTheirValues(Full());
    ExpectSeedsChangeEveryRandomStreamButNeverTheTerrain(Full(), *dir_);
    ExpectASummaryOfEachPointOverItsSeeds(Full());
}

// report.json without its timing fields (frame_ms objects, rays_per_s, realtime_factor).
std::string WithoutTimings(const std::string& json) {
    static const std::regex kFrameMs("\"frame_ms\": \\{[^}]*\\}");
    static const std::regex kRates("\"(rays_per_s|realtime_factor)\": [^,}]*");
    return std::regex_replace(std::regex_replace(json, kFrameMs, ""), kRates, "");
}

TEST_F(GridCli, ShardsMergeIntoTheUnshardedReport) {
    const fs::path d = *dir_;
    for (const char* k : {"1", "2"}) {
        ASSERT_EQ(Spanbench(std::string("run ") + kGrid + " --shard " + k + "/2 --out " +
                                (d / ("shard" + std::string(k))).string(),
                            d / "shard.log"),
                  0)
            << Slurp(d / "shard.log");
    }
    const YAML::Node part = YAML::LoadFile((d / "shard2/report.json").string());
    EXPECT_EQ(part["partial"]["shard"].as<std::string>(), "2/2");
    EXPECT_EQ(part["partial"]["points"].as<int>(), 4);
    ASSERT_EQ(part["runs"].size(), 2u);  // points 2 and 4
    EXPECT_EQ(part["runs"][1]["name"].as<std::string>(), kPoints[3]);
    EXPECT_FALSE(part["summary"]);
    ASSERT_EQ(Spanbench("merge " + (d / "shard1").string() + " " + (d / "shard2").string() +
                            " --out " + (d / "merged").string(),
                        d / "merge.log"),
              0)
        << Slurp(d / "merge.log");
    const std::string merged = Slurp(d / "merged/report.json");
    const std::string full = Slurp(Full() / "report.json");
    EXPECT_NE(merged.find("\"frame_ms\""), std::string::npos);
    EXPECT_EQ(WithoutTimings(merged), WithoutTimings(full));  // byte for byte but the timings
    ExpectSameScores(YAML::Load(full), YAML::Load(merged), "");
    // The run folders are copied into the merged folder, with the world and both maps.
    for (const std::string& p : kPoints) {
        EXPECT_EQ(Slurp(d / "merged" / p / "estimate_ndt.tum"),
                  Slurp(Full() / p / "estimate_ndt.tum"))
            << p;
    }
    EXPECT_TRUE(fs::exists(d / "merged/map_seed-1/map.yaml"));
    EXPECT_TRUE(fs::exists(d / "merged/world/world.yaml"));
    EXPECT_EQ(Slurp(d / "merged/sweep.csv"), Slurp(Full() / "sweep.csv"));
    EXPECT_EQ(Slurp(d / "merged/summary.csv"), Slurp(Full() / "summary.csv"));

    // Refused (exit 2): a missing shard, a shard twice, a shard of another experiment.
    const auto merge = [&](const std::string& dirs) {
        return Spanbench("merge " + dirs + " --out " + (d / "bad").string(), d / "bad.log");
    };
    EXPECT_EQ(merge((d / "shard1").string()), 2);
    EXPECT_NE(Slurp(d / "bad.log").find("2 of 4 grid points missing"), std::string::npos);
    EXPECT_EQ(merge((d / "shard1").string() + " " + (d / "shard1").string()), 2);
    EXPECT_NE(Slurp(d / "bad.log").find("overlap"), std::string::npos);
    fs::copy(d / "shard2", d / "other", fs::copy_options::recursive);
    const std::string text = Slurp(d / "other/report.json");
    std::ofstream(d / "other/report.json")
        << std::regex_replace(text, std::regex("\"config_hash\": \"[0-9a-f]+\""),
                              "\"config_hash\": \"0000000000000000\"");
    EXPECT_EQ(merge((d / "shard1").string() + " " + (d / "other").string()), 2);
    EXPECT_NE(Slurp(d / "bad.log").find("another experiment"), std::string::npos);
    EXPECT_EQ(merge((Full()).string()), 2);  // a complete report is not a shard
    EXPECT_FALSE(fs::exists(d / "bad/report.json"));
    // --shard is validated, naming the option.
    for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "2"}) {
        EXPECT_EQ(Spanbench(std::string("run ") + kGrid + " --shard " + bad + " --out " +
                                (d / "x").string(),
                            d / "x.log"),
                  2)
            << bad;
        EXPECT_NE(Slurp(d / "x.log").find("--shard"), std::string::npos) << bad;
    }
}

}  // namespace
