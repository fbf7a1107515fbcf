// spanbench run end to end on a tiny experiment, and its bad-input handling.
#include <algorithm>

#include "cli_helpers.hpp"

namespace {

using namespace spanbench::test;

TEST(RunCli, TinyExperimentWritesAScoredReport) {
    const fs::path dir = TempDir("tiny");
    const std::string experiment = "tests/experiment/golden/tiny.yaml";
    ASSERT_EQ(Spanbench("run --experiment " + experiment + " --out " + (dir / "out").string(),
                        dir / "log.txt"),
              0)
        << Slurp(dir / "log.txt");
    // The tiny flight stays in the tower zone: the span statistic is over no frame, printed "-".
    EXPECT_NE(Slurp(dir / "log.txt").find("span       -)"), std::string::npos)
        << Slurp(dir / "log.txt");
    const YAML::Node report = YAML::LoadFile((dir / "out/report.json").string());
    EXPECT_EQ(report["schema"].as<std::string>(), "spanbench.report/1");
    EXPECT_GT(report["sim"]["rays"].as<long long>(), 0);
    EXPECT_GT(report["map"]["wires"].as<int>(), 0);
    EXPECT_LE(report["map"]["bytes_per_wire_max"].as<int>(), 120);
    const YAML::Node run = report["runs"][0];
    EXPECT_EQ(run["speed_kmh"].as<double>(), 30.0);
    for (const char* m : {"csm", "imu_csm", "ndt", "gicp", "secant"}) {
        const YAML::Node r = run["methods"][m];
        ASSERT_TRUE(r) << m;
        EXPECT_EQ(r["frames"].as<int>(), 40);
        EXPECT_GT(r["frame_ms"]["mean"].as<double>(), 0.0) << m;
        EXPECT_TRUE(fs::exists(dir / ("out/fast/estimate_" + std::string(m) + ".tum")));
    }
    // The start of the pass is in the first tower zone, where the IMU-aided methods hold.
    EXPECT_LT(run["methods"]["imu_csm"]["ate_m"]["all"]["mean"].as<double>(), 3.0);
    EXPECT_LT(run["methods"]["ndt"]["ate_m"]["all"]["mean"].as<double>(), 3.0);
    EXPECT_TRUE(fs::exists(dir / "out/fast/groundtruth.tum"));
    // Explicit runs are named grid points: the report says which, run.json holds the entry.
    EXPECT_EQ(run["grid"]["run"].as<std::string>(), "fast");
    EXPECT_EQ(run["point"].as<int>(), 1);
    EXPECT_EQ(YAML::LoadFile((dir / "out/slow/run.json").string())["name"].as<std::string>(),
              "slow");
    EXPECT_GT(fs::file_size(dir / "out/fast/errors.png"), 10000u);
    EXPECT_GT(fs::file_size(dir / "out/fast/snapshot.png"), 10000u);
    EXPECT_NE(Slurp(dir / "out/report.md").find("| imu_csm |"), std::string::npos);
    // Frames flow in memory: no scan reaches the disk without --record.
    EXPECT_FALSE(fs::exists(dir / "out/fast/flight"));
    EXPECT_FALSE(fs::exists(dir / "out/map/mapping_flight"));
    // Two runs: a sweep over speed, one CSV row per run, and its plot.
    EXPECT_EQ(report["runs"][1]["speed_kmh"].as<double>(), 15.0);
    const std::string sweep = Slurp(dir / "out/sweep.csv");
    EXPECT_EQ(sweep.rfind("speed_kmh,missing_fraction,csm_ate_m,", 0), 0u) << sweep;
    EXPECT_EQ(std::count(sweep.begin(), sweep.end(), '\n'), 3);
    EXPECT_GT(fs::file_size(dir / "out/sweep_ate.png"), 5000u);
    // A run folder re-scored by `spanbench score --groundtruth`: the report's figures.
    ASSERT_EQ(Spanbench("score --json --world " + (dir / "out/world").string() + " --groundtruth " +
                            (dir / "out/fast/groundtruth.tum").string() + " --estimate " +
                            (dir / "out/fast/estimate_secant.tum").string(),
                        dir / "score.json"),
              0)
        << Slurp(dir / "score.json");
    const YAML::Node rescored = YAML::LoadFile((dir / "score.json").string());
    EXPECT_EQ(rescored["estimate_secant"]["ate_m"]["all"]["mean"].as<std::string>(),
              run["methods"]["secant"]["ate_m"]["all"]["mean"].as<std::string>());
    EXPECT_EQ(Spanbench("score --world " + (dir / "out/world").string() + " --estimate x.tum",
                        dir / "score_usage.txt"),
              2);
    // The same scores as before the loop became a library (golden/tiny.yaml says which).
    ExpectSameScores(YAML::LoadFile("tests/experiment/golden/tiny_report.json"), report, "");

    // --record on one thread: the same report and estimates, byte for byte, and the recorded
    // flights replayed through `spanbench localize` give them again.
    ASSERT_EQ(Spanbench("run --record --threads 1 --experiment " + experiment + " --out " +
                            (dir / "rec").string(),
                        dir / "log_rec.txt"),
              0)
        << Slurp(dir / "log_rec.txt");
    ExpectSameScores(report, YAML::LoadFile((dir / "rec/report.json").string()), "");
    EXPECT_TRUE(fs::exists(dir / "rec/fast/flight/meta.yaml"));
    EXPECT_TRUE(fs::exists(dir / "rec/map/mapping_flight/meta.yaml"));
    for (const char* m : {"imu_csm", "ndt", "secant"}) {
        const std::string name = std::string("estimate_") + m + ".tum";
        EXPECT_EQ(Slurp(dir / "rec/fast" / name), Slurp(dir / "out/fast" / name)) << m;
        ASSERT_EQ(Spanbench("localize --map " + (dir / "rec/map").string() + " --flight " +
                                (dir / "rec/fast/flight").string() + " --method " + m + " --out " +
                                (dir / "one").string(),
                            dir / "log1.txt"),
                  0)
            << Slurp(dir / "log1.txt");
        EXPECT_EQ(Slurp(dir / "one" / name), Slurp(dir / "out/fast" / name)) << m;
    }
    // A method config that is not there is bad input, never a fall-back to defaults.
    EXPECT_EQ(Spanbench("localize --map " + (dir / "rec/map").string() + " --flight " +
                            (dir / "rec/fast/flight").string() +
                            " --method csm --config /nonexistent/csm.yaml --out " +
                            (dir / "two").string(),
                        dir / "log2.txt"),
              2);
    EXPECT_NE(Slurp(dir / "log2.txt").find("/nonexistent/csm.yaml"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "two/estimate_csm.tum"));
    fs::remove_all(dir);
}

TEST(RunCli, BadExperimentExitsTwoAndWritesNothing) {
    const fs::path dir = TempDir("bad");
    std::ofstream(dir / "bad.yaml") << "name: bad\nmethods: [imu_csm, magic]\n";
    EXPECT_EQ(Spanbench("run --experiment " + (dir / "bad.yaml").string() + " --out " +
                            (dir / "out").string(),
                        dir / "log.txt"),
              2);
    EXPECT_NE(Slurp(dir / "log.txt").find("bad.yaml:2: methods"), std::string::npos)
        << Slurp(dir / "log.txt");
    EXPECT_FALSE(fs::exists(dir / "out"));
    std::ofstream(dir / "typo.yaml") << "name: typo\nframes: 10\nspeed: 3\n";
    EXPECT_EQ(Spanbench("run --experiment " + (dir / "typo.yaml").string() + " --out " +
                            (dir / "out").string(),
                        dir / "log.txt"),
              2);
    EXPECT_NE(Slurp(dir / "log.txt").find("typo.yaml:3: speed: unknown key"), std::string::npos);
    // An inspection run beyond the mapped stretch is refused, not scored.
    std::ofstream(dir / "unmapped.yaml")
        << "name: unmapped\nsensor: configs/sensors/vlp16_single.yaml\n"
           "mapping_frames: 10\nframes: 200\nmethods: [csm]\n"
           "runs:\n  - {name: far, speed_kmh: 30}\n";
    EXPECT_EQ(Spanbench("run --experiment " + (dir / "unmapped.yaml").string() + " --out " +
                            (dir / "out2").string(),
                        dir / "log.txt"),
              2);
    EXPECT_NE(Slurp(dir / "log.txt").find("outside the mapped"), std::string::npos)
        << Slurp(dir / "log.txt");
    EXPECT_FALSE(fs::exists(dir / "out2/report.json"));
    fs::remove_all(dir);
}

}  // namespace
