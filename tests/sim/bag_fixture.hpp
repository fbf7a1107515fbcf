// A short recorded flight, its map and its ROS bag export, made once per build with the built
// spanbench binary (the bag and KITTI suites share it).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../bad_input/cli.hpp"

namespace spanbench::bag_test {

namespace fs = std::filesystem;

using bad_input::Cli;
using bad_input::CliRun;
using bad_input::Read;
using bad_input::Shell;

/// A 3-tower world, a 20-scan single-ray inspection flight, a map from 40 mapping scans and the
/// flight exported to flight.bag: made once per build of the binary (under build/), shared by
/// every test process; Path() is a per-process scratch directory.
class BagFlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("spanbench_bag_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const auto stamp = fs::last_write_time(SPANBENCH_CLI).time_since_epoch().count();
        shared_ = fs::path(SPANBENCH_CLI).parent_path().parent_path() / "bag_corpus" /
                  std::to_string(stamp);
        if (!fs::exists(shared_ / "flight.bag")) MakeShared();
    }
    static void MakeShared() {
        // Recordings name their world by absolute path: made in a stage of the final name's
        // parent, the world first under its final name.
        const fs::path stage = shared_.string() + ".tmp-" + std::to_string(::getpid());
        fs::remove_all(stage);
        fs::create_directories(stage);
        std::ofstream(stage / "tiny.yaml")
            << "name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
               "terrain: {cell_m: 8, margin_m: 40}\ntrees: {count: 0}\n";
        const std::string world = shared_.string() + ".world-" + std::to_string(::getpid());
        const std::string sensor = " --sensor configs/sensors/vlp16_single.yaml";
        Must("world --config " + (stage / "tiny.yaml").string() + " --out " + world);
        Must("fly --world " + world + " --flight configs/flights/inspect.yaml --frames 20" +
             sensor + " --out " + (stage / "flight").string());
        // 40 mapping scans map a few wires in ideal conditions with per-frame map noise (the
        // realistic default maps none from so short a pass, and a map without wires is refused).
        Must("map --world " + world + " --frames 40" + sensor +
             " --conditions configs/conditions/ideal.yaml --map-noise iid --out " +
             (stage / "map").string());
        Must("export --flight " + (stage / "flight").string() + " --format rosbag --out " +
             (stage / "flight.bag").string());
        std::error_code ec;
        fs::rename(stage, shared_, ec);  // another process may have won
        fs::remove_all(stage, ec);
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }  // leaves the shared corpus
    static void Must(const std::string& args) {
        const CliRun r = Cli(args);
        ASSERT_EQ(r.code, 0) << args << "\n" << r.output;
    }
    /// The shared world, flight, map and flight.bag.
    static std::string Shared(const std::string& name) { return (shared_ / name).string(); }
    static std::string Path(const std::string& name) { return (dir_ / name).string(); }
    static fs::path dir_, shared_;
};
inline fs::path BagFlight::dir_;
inline fs::path BagFlight::shared_;

}  // namespace spanbench::bag_test
