// spanbench run end to end on a tiny experiment, and its bad-input handling.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("spanbench_run_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

int Spanbench(const std::string& args, const fs::path& log) {
    const std::string cmd =
        std::string(SPANBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(RunCli, TinyExperimentWritesAScoredReport) {
    const fs::path dir = TempDir("tiny");
    std::ofstream(dir / "tiny.yaml") << "name: tiny\n"
                                        "sensor: configs/sensors/vlp16_single.yaml\n"
                                        "mapping_frames: 300\n"
                                        "frames: 40\n"
                                        "snapshot_frame: 20\n"
                                        "methods: [imu_csm, ndt]\n"
                                        "runs:\n  - {name: fast, speed_kmh: 30}\n"
                                        "  - {name: slow, speed_kmh: 15, frames: 20}\n";
    ASSERT_EQ(Spanbench("run --experiment " + (dir / "tiny.yaml").string() + " --out " +
                            (dir / "out").string(),
                        dir / "log.txt"),
              0)
        << Slurp(dir / "log.txt");
    const YAML::Node report = YAML::LoadFile((dir / "out/report.json").string());
    EXPECT_EQ(report["schema"].as<std::string>(), "spanbench.report/1");
    EXPECT_GT(report["sim"]["rays"].as<long long>(), 0);
    EXPECT_GT(report["map"]["wires"].as<int>(), 0);
    EXPECT_LE(report["map"]["bytes_per_wire_max"].as<int>(), 120);
    const YAML::Node run = report["runs"][0];
    EXPECT_EQ(run["speed_kmh"].as<double>(), 30.0);
    for (const char* m : {"imu_csm", "ndt"}) {
        const YAML::Node r = run["methods"][m];
        ASSERT_TRUE(r) << m;
        EXPECT_EQ(r["frames"].as<int>(), 40);
        // The start of the pass is in the first tower zone, where both methods hold.
        EXPECT_LT(r["ate_m"]["all"]["mean"].as<double>(), 3.0) << m;
        EXPECT_GT(r["frame_ms"]["mean"].as<double>(), 0.0) << m;
        EXPECT_TRUE(fs::exists(dir / ("out/fast/estimate_" + std::string(m) + ".tum")));
    }
    EXPECT_GT(fs::file_size(dir / "out/fast/errors.png"), 10000u);
    EXPECT_GT(fs::file_size(dir / "out/fast/snapshot.png"), 10000u);
    EXPECT_NE(Slurp(dir / "out/report.md").find("| imu_csm |"), std::string::npos);
    // Two runs: a sweep over speed, one CSV row per run, and its plot.
    EXPECT_EQ(report["runs"][1]["speed_kmh"].as<double>(), 15.0);
    const std::string sweep = Slurp(dir / "out/sweep.csv");
    EXPECT_EQ(sweep.rfind("speed_kmh,missing_fraction,imu_csm_ate_m,", 0), 0u) << sweep;
    EXPECT_EQ(std::count(sweep.begin(), sweep.end(), '\n'), 3);
    EXPECT_GT(fs::file_size(dir / "out/sweep_ate.png"), 5000u);
    // Determinism: the same estimate, byte for byte, on one thread.
    for (const char* m : {"imu_csm", "ndt"}) {
        ASSERT_EQ(Spanbench("localize --map " + (dir / "out/map").string() + " --flight " +
                                (dir / "out/fast/flight").string() + " --method " + m +
                                " --threads 1 --out " + (dir / "one").string(),
                            dir / "log1.txt"),
                  0)
            << Slurp(dir / "log1.txt");
        const std::string name = std::string("estimate_") + m + ".tum";
        EXPECT_EQ(Slurp(dir / "one" / name), Slurp(dir / "out/fast" / name)) << m;
    }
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
    fs::remove_all(dir);
}

}  // namespace
