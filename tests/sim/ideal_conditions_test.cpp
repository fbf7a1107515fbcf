// The ideal conditions reproduce the recordings made before conditions existed: the default
// world's first 30 frames of inspect.yaml with vlp16.yaml and adis16448.yaml hash to the
// digests of main at b9c7993 (sha256sum of groundtruth.tum, trajectory.tum, imu.csv and of
// the scans concatenated in order). The default conditions change them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct ShellRun {
    int code = -1;
    std::string output;
};

ShellRun Shell(const std::string& cmd) {
    ShellRun r;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    char buf[512];
    while (p && fgets(buf, sizeof(buf), p)) r.output += buf;
    const int status = p ? pclose(p) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string Sha256(const std::string& files) {
    const ShellRun r = Shell("cat " + files + " | sha256sum");
    return r.output.substr(0, 64);
}

class IdealConditions : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("spanbench_ideal_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        const ShellRun w =
            Shell(std::string(SPANBENCH_CLI) +
                  " world --config worlds/presets/default.yaml --out " + (dir_ / "world").string());
        ASSERT_EQ(w.code, 0) << w.output;
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static fs::path Fly(const std::string& name, const std::string& conditions) {
        const fs::path out = dir_ / name;
        const ShellRun r =
            Shell(std::string(SPANBENCH_CLI) + " fly --world " + (dir_ / "world").string() +
                  " --flight configs/flights/inspect.yaml --sensor "
                  "configs/sensors/vlp16.yaml --imu configs/imus/adis16448.yaml "
                  "--frames 30 --out " +
                  out.string() + conditions);
        EXPECT_EQ(r.code, 0) << r.output;
        return out;
    }
    static fs::path dir_;
};
fs::path IdealConditions::dir_;

constexpr const char* kGroundtruth =
    "d5aaf1310a6154dd80b3ce2824dd6c0324fc5638c1014cc267e62a5113251fbd";
constexpr const char* kTrajectory =
    "ae2957a51892dd6904d8b7568a7571ba7bd36e9187face1749c8297d50f80cbb";
constexpr const char* kImu = "1e8c51210b88a52dd67185d07945a63c953ee1ced439beda97f34de9f1c347d5";
constexpr const char* kScans = "51d19a8f5254f78a2ba93136d89abc8b0ea0fbddafcb2f85920ad74d80104f41";

TEST_F(IdealConditions, ReproduceTodaysRecordingByteForByte) {
    for (const std::string& conditions :
         {std::string(" --conditions configs/conditions/ideal.yaml")}) {
        const fs::path f = Fly("ideal", conditions);
        EXPECT_EQ(Sha256((f / "groundtruth.tum").string()), kGroundtruth) << conditions;
        EXPECT_EQ(Sha256((f / "trajectory.tum").string()), kTrajectory) << conditions;
        EXPECT_EQ(Sha256((f / "imu.csv").string()), kImu) << conditions;
        EXPECT_EQ(Sha256((f / "scans/*.pcd").string()), kScans) << conditions;
        EXPECT_FALSE(fs::exists(f / "conductor_sway.csv")) << conditions;
    }
}

TEST_F(IdealConditions, DefaultConditionsChangeTheImuAndTheScans) {
    const fs::path f = Fly("default", " --conditions configs/conditions/default.yaml");
    EXPECT_NE(Sha256((f / "imu.csv").string()), kImu);
    EXPECT_NE(Sha256((f / "scans/*.pcd").string()), kScans);
    const ShellRun meta = Shell("grep -c conductor_temperature_c " + (f / "meta.yaml").string());
    EXPECT_EQ(meta.output, "1\n");
    // The wires swayed: each scan's turn of each of the 52 wires, a row per frame.
    const ShellRun rows = Shell("wc -l < " + (f / "conductor_sway.csv").string());
    EXPECT_EQ(rows.output, "31\n");
    const ShellRun cols =
        Shell("head -1 " + (f / "conductor_sway.csv").string() + " | tr ',' '\\n' | wc -l");
    EXPECT_EQ(cols.output, "53\n");
    const ShellRun moved = Shell("awk -F, 'NR > 1 && ($5 > 1e-4 || $5 < -1e-4)' " +
                                 (f / "conductor_sway.csv").string() + " | wc -l");
    EXPECT_NE(moved.output, "0\n");
}

// Realistic by default: a flight without --conditions is the default.yaml flight, byte for byte.
TEST_F(IdealConditions, NoConditionsMeansTheRealisticDefault) {
    const fs::path plain = Fly("plain", "");
    const fs::path named = Fly("named", " --conditions configs/conditions/default.yaml");
    for (const char* file : {"groundtruth.tum", "imu.csv", "scans/*.pcd", "conductor_sway.csv"}) {
        EXPECT_EQ(Sha256((plain / file).string()), Sha256((named / file).string())) << file;
    }
    EXPECT_NE(Sha256((plain / "imu.csv").string()), kImu);
}

TEST_F(IdealConditions, BadConditionsExitTwoNamingFileLineAndKey) {
    std::ofstream(dir_ / "typo.yaml") << "name: typo\nclock:\n  imu_offset_s: 0.005\n";
    const ShellRun fly =
        Shell(std::string(SPANBENCH_CLI) + " fly --world " + (dir_ / "world").string() +
              " --flight configs/flights/inspect.yaml --frames 2 --out " +
              (dir_ / "typo").string() + " --conditions " + (dir_ / "typo.yaml").string());
    EXPECT_EQ(fly.code, 2) << fly.output;
    EXPECT_NE(fly.output.find("typo.yaml:3: clock.imu_offset_s"), std::string::npos) << fly.output;
    // The experiment key: a missing file is refused before anything runs.
    std::ofstream(dir_ / "exp.yaml") << "name: exp\nconditions: /nonexistent/c.yaml\n";
    const ShellRun run = Shell(std::string(SPANBENCH_CLI) + " run --experiment " +
                               (dir_ / "exp.yaml").string() + " --out " + (dir_ / "exp").string());
    EXPECT_EQ(run.code, 2) << run.output;
    EXPECT_NE(run.output.find("exp.yaml:2: conditions"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir_ / "exp" / "report.json"));
}

}  // namespace
