// MCAP recordings as others make them (Ouster's fields, PoseStamped truth, /tf_static, lz4 and
// zstd chunks), and bad ones: truncated at any cut, another compression, a topic of the wrong
// schema, a corrupt chunk or summary. Each is exit 2 naming the file and what is wrong, and
// localize writes nothing.
#include <gtest/gtest.h>

#include <cstring>

#include "mcap_fixture.hpp"
#include "spanbench/sim/mcap.hpp"

namespace spanbench::bag_test {
namespace {

using McapFormats = McapFlight;

const sim::BagTopics kOuster{"/os_cloud_node/points", "/os_cloud_node/imu", "/pose"};
const std::int64_t kT0 = 1700000100LL * 1000000000LL;

TEST_F(McapFormats, AnOusterRecordingReadsInEveryCompression) {
    for (const char* c : {"", "zstd", "lz4"}) {
        SCOPED_TRACE(c);
        const std::string path = Path(std::string("ouster_") + c + ".mcap");
        WriteRecording(path, OusterRecording(kT0), c, 600);  // several chunks
        sim::McapReader r(path, kOuster);
        const sim::FlightRecord& rec = r.record();
        ASSERT_EQ(rec.frames, 3);
        EXPECT_NEAR(rec.scan_period_s, 0.1, 1e-6);  // stamps near 1.7e9 s: 0.24 us apart
        EXPECT_EQ(rec.groundtruth[0].t, 1700000100.0);
        EXPECT_NEAR(rec.groundtruth[2].T.translation().x(), 2.0, 1e-12);
        EXPECT_NEAR(rec.T_body_imu.translation().z(), 0.05, 1e-12);
        ASSERT_EQ(rec.imu.size(), 30u);
        const sim::RecordedFrame f = r.Next();
        ASSERT_EQ(f.points.size(), 8u);
        EXPECT_EQ(f.points[3].x, 13.0f);
        EXPECT_EQ(f.points[3].intensity, 103.0f);
        EXPECT_EQ(f.points[3].ring, 3);
        EXPECT_FLOAT_EQ(f.points[3].time, 0.003f);
    }
}

// Anyone's recording through the CLI: the flight's own export with its meta left out reads as a
// foreign one (extrinsic from /tf_static, period from the stamps).
TEST_F(McapFormats, LocalizeReadsAForeignRecordingByItsMagic) {
    const std::string path = Path("ouster.bag");  // the extension says nothing
    WriteRecording(path, OusterRecording(kT0), "lz4");
    const CliRun r = Cli("localize --map " + Shared("map") + " --bag " + path +
                         " --lidar-topic /os_cloud_node/points --imu-topic /os_cloud_node/imu "
                         "--gt-topic /pose --method imu_csm --out " +
                         Path("est_ouster"));
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string tum = Read(dir_ / "est_ouster" / "estimate_imu_csm.tum");
    EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 3) << tum;
}

// localize --bag BAD: exit 2, one line naming the file and `what`; no output folder.
void ExpectBadRecording(const std::string& bag, const std::string& out, const std::string& what,
                        const std::string& map, const std::string& topics = "") {
    const CliRun r =
        Cli("localize --map " + map + " --bag " + bag + topics + " --method csm --out " + out);
    bad_input::ExpectRefused(r, {bag, what});
    EXPECT_FALSE(fs::exists(out)) << out;
}

TEST_F(McapFormats, TruncatedAtAnyCutIsExitTwo) {
    const std::string whole = Read(Mcap("none"));
    const std::size_t cuts[] = {0,
                                5,
                                8,
                                30,
                                whole.size() / 3,
                                whole.size() / 2,
                                whole.size() - 40,
                                whole.size() - 9,
                                whole.size() - 1};
    for (const std::size_t cut : cuts) {
        SCOPED_TRACE(cut);
        const std::string path = Path("cut_" + std::to_string(cut) + ".mcap");
        bad_input::Write(path, whole.substr(0, cut));
        const bool magic = cut >= 8;
        const CliRun r = Cli("localize --map " + Shared("map") + " --bag " + path +
                             " --method csm --out " + Path("est_cut"));
        // Fewer than 8 bytes are no MCAP file: read as a ROS 1 bag, refused as such.
        bad_input::ExpectRefused(r, {path});
        if (magic) {
            EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
        }
        EXPECT_FALSE(fs::exists(Path("est_cut")));
    }
}

TEST_F(McapFormats, AnotherCompressionIsExitTwo) {
    const std::string path = Path("brotli.mcap");
    WriteRecording(path, OusterRecording(kT0), "brotli");
    ExpectBadRecording(path, Path("est_brotli"), "compression 'brotli' is not supported",
                       Shared("map"),
                       " --lidar-topic /os_cloud_node/points --imu-topic /os_cloud_node/imu"
                       " --gt-topic /pose");
}

TEST_F(McapFormats, ATopicOfAnotherSchemaIsExitTwo) {
    std::vector<Topic> topics = OusterRecording(kT0);
    topics[1].schema = "std_msgs/msg/String";  // the IMU topic
    const std::string path = Path("schema.mcap");
    WriteRecording(path, topics);
    ExpectBadRecording(path, Path("est_schema"),
                       "topic '/os_cloud_node/imu' is std_msgs/msg/String, expected "
                       "sensor_msgs/msg/Imu",
                       Shared("map"),
                       " --lidar-topic /os_cloud_node/points --imu-topic /os_cloud_node/imu"
                       " --gt-topic /pose");
}

TEST_F(McapFormats, BadCrcsAreExitTwo) {
    const std::string whole = Read(Mcap("none"));
    // A byte of the first chunk's records (the meta text): the chunk's CRC.
    std::size_t chunk = 8;
    while (whole[chunk] != 0x06) {
        std::uint64_t n;
        std::memcpy(&n, whole.data() + chunk + 1, 8);
        chunk += 9 + n;
    }
    std::string bad = whole;
    bad[chunk + 9 + 8 + 8 + 8 + 4 + 4 + 8 + 60] ^= 0x40;
    bad_input::Write(Path("crc_chunk.mcap"), bad);
    ExpectBadRecording(Path("crc_chunk.mcap"), Path("est_crc"), "bad CRC of its records",
                       Shared("map"));
    // A byte of the summary (the first Schema's id): the footer's summary CRC.
    std::size_t at = whole.size() - 8 - 29 + 9;
    std::uint64_t summary_start;
    std::memcpy(&summary_start, whole.data() + at, 8);
    bad = whole;
    bad[summary_start + 9 + 1] ^= 0x01;
    bad_input::Write(Path("crc_summary.mcap"), bad);
    ExpectBadRecording(Path("crc_summary.mcap"), Path("est_crc"), "bad summary CRC", Shared("map"));
}

TEST_F(McapFormats, LyingLengthsAreExitTwoBeforeAnyAllocation) {
    std::string whole = Read(Mcap("none"));
    // The Header record's length set to 2^62: past the data section.
    const std::uint64_t huge = std::uint64_t(1) << 62;
    std::memcpy(&whole[9], &huge, 8);
    bad_input::Write(Path("huge.mcap"), whole);
    ExpectBadRecording(Path("huge.mcap"), Path("est_huge"), "runs past the data section",
                       Shared("map"));
}

}  // namespace
}  // namespace spanbench::bag_test
