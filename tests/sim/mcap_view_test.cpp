// The MCAP export's viewing topics: the prior map as MarkerArrays (--map), estimates and the
// ground truth as Paths (--estimate), once at the first scan, beside a flight that still reads
// back whole; the shipped Foxglove layout names only topics the export writes; a bad --map or
// --estimate is exit 2 naming the file (and line) and writes nothing. Their values are checked
// by an independent decoder in mcap_node_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "bag_fixture.hpp"
#include "mcap_file.hpp"
#include "spanbench/sim/mcap.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::bag_test {
namespace {

class McapView : public BagFlight {
  protected:
    static void SetUpTestSuite() {
        BagFlight::SetUpTestSuite();
        Must("localize --flight " + Shared("flight") + " --map " + Shared("map") +
             " --method secant_plus --out " + Path("est"));
        // A hand-written estimate: the truth 0.5 m higher, with a comment and a blank line.
        std::string text = "# t x y z qx qy qz qw\n\n";
        const sim::FlightReader flight(Shared("flight"));
        for (const io::StampedPose& p : flight.groundtruth()) {
            io::StampedPose q = p;
            q.T.translation().z() += 0.5;
            text += io::FormatTumLine(q);
        }
        bad_input::Write(Path("estimate_offset.tum"), text);
        Must("export --flight " + Shared("flight") + " --format mcap --compression none" +
             ViewOptions() + " --out " + Path("view.mcap"));
    }
    static std::string ViewOptions() {
        return " --map " + Shared("map") + " --estimate " + Path("est/estimate_secant_plus.tum") +
               " --estimate " + Path("estimate_offset.tum");
    }
    /// Per topic: its schema name and its messages' log times.
    struct TopicSeen {
        std::string schema;
        std::vector<std::uint64_t> times;
    };
    static std::map<std::string, TopicSeen> Topics(const std::string& path) {
        sim::mcap_io::McapFile f(path);
        std::map<std::uint16_t, std::vector<std::uint64_t>> times;
        std::uint64_t last = 0;
        f.ReadAll([&](const sim::mcap_io::Message& m, const sim::mcap_io::MessageRef&) {
            EXPECT_GE(m.log_time, last) << "messages out of stamp order";
            last = m.log_time;
            times[m.channel].push_back(m.log_time);
        });
        std::map<std::string, TopicSeen> out;
        for (const auto& [id, ch] : f.channels()) {
            out[ch.topic] = {f.schemas().at(ch.schema_id).name, times[id]};
        }
        return out;
    }
};

TEST_F(McapView, MapAndEstimatesAreMarkerArraysAndPathsOnceAtTheFirstScan) {
    const std::map<std::string, TopicSeen> topics = Topics(Path("view.mcap"));
    const std::map<std::string, std::string> want = {
        {"/map/wires", "visualization_msgs/msg/MarkerArray"},
        {"/map/towers", "visualization_msgs/msg/MarkerArray"},
        {"/ground_truth/path", "nav_msgs/msg/Path"},
        {"/estimate/secant_plus", "nav_msgs/msg/Path"},
        {"/estimate/offset", "nav_msgs/msg/Path"}};
    const std::uint64_t first_scan = topics.at("/velodyne_points").times.at(0);
    for (const auto& [topic, schema] : want) {
        ASSERT_TRUE(topics.count(topic)) << topic;
        EXPECT_EQ(topics.at(topic).schema, schema) << topic;
        EXPECT_EQ(topics.at(topic).times, std::vector<std::uint64_t>{first_scan}) << topic;
    }
    EXPECT_EQ(topics.size(), 6 + want.size());  // the flight's six topics beside them
    EXPECT_EQ(topics.at("/velodyne_points").times.size(), 20u);
    // Without --map or --estimate: the ground truth's path only.
    const std::string cmd = "export --flight " + Shared("flight") + " --format mcap --out ";
    ASSERT_EQ(Cli(cmd + Path("plain.mcap")).code, 0);
    const std::map<std::string, TopicSeen> bare = Topics(Path("plain.mcap"));
    EXPECT_EQ(bare.size(), 7u);
    EXPECT_TRUE(bare.count("/ground_truth/path"));
    EXPECT_FALSE(bare.count("/map/wires"));
    // The same inputs give the same bytes; the flight reads back whole beside the new topics.
    ASSERT_EQ(Cli(cmd + Path("again.mcap") + " --compression none" + ViewOptions()).code, 0);
    EXPECT_EQ(bad_input::Read(Path("again.mcap")), bad_input::Read(Path("view.mcap")));
    sim::McapReader reader(Path("view.mcap"));
    EXPECT_EQ(reader.record().frames, 20);
    for (int k = 0; k < 20; ++k) EXPECT_EQ(reader.Next().index, k);
}

TEST_F(McapView, FoxgloveLayoutNamesOnlyTopicsTheExportWrites) {
    std::string topics;
    for (const auto& [topic, seen] : Topics(Path("view.mcap"))) topics += " " + topic;
    const CliRun r =
        Shell("python3 tests/sim/check_layout.py configs/foxglove/spanbench_layout.json" + topics);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: "), std::string::npos) << r.output;
    // The checker refuses a layout naming a topic the export lacks.
    const CliRun missing =
        Shell("python3 tests/sim/check_layout.py configs/foxglove/spanbench_layout.json /imu /tf");
    EXPECT_EQ(missing.code, 1) << missing.output;
    EXPECT_NE(missing.output.find("which the export does not write"), std::string::npos)
        << missing.output;
}

TEST_F(McapView, BadMapOrEstimateIsExitTwoNamingTheFileAndWritesNothing) {
    const std::string out = Path("bad.mcap");
    const std::string cmd = "export --flight " + Shared("flight") + " --out " + out;
    auto refused = [&](const std::string& options, std::initializer_list<std::string> needles) {
        SCOPED_TRACE(options);
        bad_input::ExpectRefused(Cli(cmd + " --format mcap" + options), needles);
        EXPECT_FALSE(std::filesystem::exists(out));
    };
    refused(" --map " + Path("no_map"), {Path("no_map"), "no such map folder"});
    std::filesystem::create_directories(Path("empty_map"));
    refused(" --map " + Path("empty_map"), {Path("empty_map") + "/map.yaml"});
    refused(" --estimate " + Path("none.tum"), {Path("none.tum"), "no such file"});
    bad_input::Write(Path("estimate_cut.tum"), "0.0 1 2 3 0 0 0 1\n\n0.1 1 2 3 0 0\n");
    refused(" --estimate " + Path("estimate_cut.tum"),
            {Path("estimate_cut.tum") + ":3:", "6 columns"});
    // Stamped from the export's epoch (a ROS pipeline's TUM): not the flight's time.
    bad_input::Write(Path("estimate_epoch.tum"), "# from a bag\n1700000000.0 1 2 3 0 0 0 1\n");
    refused(" --estimate " + Path("estimate_epoch.tum"),
            {Path("estimate_epoch.tum") + ":2:", "outside the flight", "epoch"});
    std::filesystem::create_directories(Path("other"));
    std::filesystem::copy_file(Path("estimate_offset.tum"), Path("other/estimate_offset.tum"),
                               std::filesystem::copy_options::overwrite_existing);
    refused(" --estimate " + Path("estimate_offset.tum") + " --estimate " +
                Path("other/estimate_offset.tum"),
            {Path("other/estimate_offset.tum"), "/estimate/offset"});
    bad_input::ExpectRefused(Cli(cmd + " --format rosbag --map " + Shared("map")),
                             {"--map", "--format mcap"});
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace spanbench::bag_test
