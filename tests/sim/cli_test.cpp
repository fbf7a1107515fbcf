// spanbench fly end to end: bad YAML exits 2 naming file:line: key; a short flight records a
// complete, readable directory.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string output;
};

// `command` as a shell runs it (a `cd` first, another binary).
CliRun CliIn(const std::string& command) {
    CliRun r;
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    char buf[512];
    while (p && fgets(buf, sizeof(buf), p)) r.output += buf;
    const int status = p ? pclose(p) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

CliRun Cli(const std::string& args) { return CliIn(std::string(SPANBENCH_CLI) + " " + args); }

void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

class FlyCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("spanbench_fly_cli_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        Write(dir_ / "tiny.yaml",
              "name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
              "terrain: {cell_m: 8, margin_m: 40}\ntrees: {count: 0}\n");
        const CliRun w = Cli("world --config " + (dir_ / "tiny.yaml").string() + " --out " +
                             (dir_ / "world").string());
        ASSERT_EQ(w.code, 0) << w.output;
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static std::string Fly(const std::string& extra) {
        return "fly --world " + (dir_ / "world").string() + " --out " + (dir_ / "flight").string() +
               " --sensor configs/sensors/vlp16.yaml --imu configs/imus/adis16448.yaml " + extra;
    }
    static fs::path dir_;
};
fs::path FlyCli::dir_;

TEST_F(FlyCli, BadFlightYamlExitsTwoWithFileLineKey) {
    const fs::path bad = dir_ / "bad_flight.yaml";
    Write(bad, "name: x\npattern: inspection\nspeed_kmh: 500\n");
    const CliRun r = Cli(Fly("--flight " + bad.string()));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ":3: speed_kmh"), std::string::npos) << r.output;
    Write(bad, "name: x\nfaults:\n  dropout_rat: 0.1\n");
    const CliRun typo = Cli(Fly("--flight " + bad.string()));
    EXPECT_EQ(typo.code, 2);
    EXPECT_NE(typo.output.find(bad.string() + ":3: faults.dropout_rat: unknown key"),
              std::string::npos)
        << typo.output;
    EXPECT_FALSE(fs::exists(dir_ / "flight" / "meta.yaml"));
}

TEST_F(FlyCli, BadSensorYamlExitsTwoWithFileLineKey) {
    const fs::path bad = dir_ / "bad_sensor.yaml";
    Write(bad, "rotation_hz: 10\nsubrays: 40\n");
    const CliRun r = Cli("fly --world " + (dir_ / "world").string() +
                         " --flight configs/flights/inspect.yaml --sensor " + bad.string() +
                         " --out " + (dir_ / "flight").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ":2: subrays"), std::string::npos) << r.output;
}

TEST_F(FlyCli, ShortFlightIsCompleteAndReadable) {
    const CliRun r = Cli(Fly("--flight configs/flights/inspect.yaml --frames 3 --threads 2"));
    ASSERT_EQ(r.code, 0) << r.output;
    const FlightReader reader((dir_ / "flight").string());
    EXPECT_EQ(reader.frame_count(), 3);
    EXPECT_EQ(fs::path(reader.world_dir()).filename(), "world");
    // At the first tower, beside and below the conductors: tower and conductor returns.
    int tower = 0, conductor = 0;
    for (const ScanPoint& p : reader.Frame(2).points) {
        tower += p.label == static_cast<std::uint16_t>(worlds::Label::kTower);
        conductor += p.label == static_cast<std::uint16_t>(worlds::Label::kConductor);
    }
    EXPECT_GT(tower, 20);
    EXPECT_GT(conductor, 5);
}

// The shipped configs are found from any working folder: the defaults and the configs/... names
// resolve to the source tree for this build tree's binary; a copy in the working folder wins.
TEST_F(FlyCli, FindsTheShippedConfigsFromAnotherFolder) {
    const std::string in_dir = "cd " + dir_.string() + " && ";
    const std::string fly = std::string(SPANBENCH_CLI) +
                            " fly --world world --flight configs/flights/inspect.yaml --frames 2 ";
    const CliRun here = CliIn(in_dir + fly + "--out from_other_folder");
    ASSERT_EQ(here.code, 0) << here.output;
    EXPECT_EQ(FlightReader((dir_ / "from_other_folder").string()).frame_count(), 2);
    fs::create_directories(dir_ / "configs" / "sensors");
    Write(dir_ / "configs" / "sensors" / "vlp16.yaml", "rotation_hz: 10\nsubrays: 40\n");
    const CliRun own = CliIn(in_dir + fly + "--out with_own_sensor");
    EXPECT_EQ(own.code, 2) << own.output;
    EXPECT_NE(own.output.find("configs/sensors/vlp16.yaml:2: subrays"), std::string::npos)
        << own.output;
    fs::remove_all(dir_ / "configs");
}

// `cmake --install` puts the CLI beside share/spanbench, where an installed binary finds the
// configs and world presets from any folder.
TEST_F(FlyCli, InstalledBinaryFindsItsShareFolder) {
    const fs::path prefix = dir_ / "prefix";
    const CliRun install = CliIn("cmake --install " + std::string(SPANBENCH_BINARY_DIR) +
                                 " --prefix " + prefix.string() + " > /dev/null");
    ASSERT_EQ(install.code, 0) << install.output;
    ASSERT_TRUE(fs::is_regular_file(prefix / "share/spanbench/configs/sensors/vlp16.yaml"));
    ASSERT_TRUE(fs::is_regular_file(prefix / "share/spanbench/worlds/presets/default.yaml"));
    const CliRun r = CliIn("cd " + dir_.string() + " && " + (prefix / "bin/spanbench").string() +
                           " fly --world world --flight configs/flights/inspect.yaml --frames 2 "
                           "--out installed_flight");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(FlightReader((dir_ / "installed_flight").string()).frame_count(), 2);
}

}  // namespace
}  // namespace spanbench::sim
