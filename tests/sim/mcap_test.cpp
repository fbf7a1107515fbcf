// Flights as ROS 2 recordings (MCAP): the export read back is the recording bit for bit (record,
// scans, estimates in process and through `spanbench localize --bag`), the same bytes for the
// same flight, and the file's records as the MCAP specification lays them out, checked by a
// walk written here (zlib's CRC-32, libzstd).
#include "spanbench/sim/mcap.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "mcap_fixture.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::bag_test {
namespace {

using McapRoundTrip = McapFlight;

std::string TumText(const std::vector<io::StampedPose>& poses) {
    std::string text;
    for (const io::StampedPose& p : poses) text += io::FormatTumLine(p);
    return text;
}

TEST_F(McapRoundTrip, RecordAndScansReadBackBitForBitInEveryCompression) {
    sim::FlightReader folder(Shared("flight"));
    const sim::FlightRecord& a = folder.record();
    ASSERT_EQ(a.frames, 20);
    std::vector<sim::RecordedFrame> frames;
    for (int k = 0; k < a.frames; ++k) frames.push_back(folder.Next());
    for (const char* c : {"zstd", "lz4", "none"}) {
        SCOPED_TRACE(c);
        sim::McapReader mcap(Mcap(c));
        const sim::FlightRecord& b = mcap.record();
        ASSERT_EQ(b.frames, a.frames);
        EXPECT_EQ(b.scan_period_s, a.scan_period_s);
        EXPECT_EQ(b.T_body_lidar.matrix(), a.T_body_lidar.matrix());
        EXPECT_EQ(b.T_body_imu.matrix(), a.T_body_imu.matrix());
        EXPECT_EQ(b.world_dir, a.world_dir);
        for (int k = 0; k < a.frames; ++k) {
            EXPECT_EQ(b.groundtruth[k].t, a.groundtruth[k].t) << k;
            EXPECT_EQ(b.groundtruth[k].T.matrix(), a.groundtruth[k].T.matrix()) << k;
        }
        ASSERT_EQ(b.imu.size(), a.imu.size());
        for (std::size_t i = 0; i < a.imu.size(); ++i) {
            ASSERT_EQ(b.imu[i].t, a.imu[i].t) << i;
            ASSERT_EQ(b.imu[i].gyro, a.imu[i].gyro) << i;
            ASSERT_EQ(b.imu[i].accel, a.imu[i].accel) << i;
        }
        for (const sim::RecordedFrame& x : frames) {
            const sim::RecordedFrame y = mcap.Next();
            ASSERT_EQ(y.index, x.index);
            ASSERT_EQ(y.t_start, x.t_start);
            ASSERT_EQ(y.points.size(), x.points.size());
            ASSERT_GT(x.points.size(), 100u);
            for (std::size_t i = 0; i < x.points.size(); ++i) {
                const sim::ScanPoint &p = x.points[i], &q = y.points[i];
                ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z && p.intensity == q.intensity &&
                            p.ring == q.ring && p.time == q.time)
                    << "frame " << x.index << " point " << i;
            }
        }
        EXPECT_THROW(mcap.Next(), std::out_of_range);
    }
}

TEST_F(McapRoundTrip, MethodsGiveByteIdenticalTumInProcess) {
    const localizer::PriorMap map = localizer::LoadMap(Shared("map"));
    std::vector<loop::MethodSpec> methods;
    for (const char* m : {"imu_csm", "secant"}) {
        methods.push_back({m, std::string("configs/localizer/") + m + ".yaml", {}});
    }
    sim::FlightReader folder(Shared("flight"));
    sim::McapReader mcap(Mcap("lz4"));
    const auto a = loop::Localize(folder, methods, map);
    const auto b = loop::Localize(mcap, methods, map);
    for (std::size_t m = 0; m < methods.size(); ++m) {
        const std::string tum = TumText(loop::StoredEstimate(a[m]));
        EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 20) << methods[m].name;
        EXPECT_EQ(TumText(loop::StoredEstimate(b[m])), tum) << methods[m].name;
    }
}

TEST_F(McapRoundTrip, LocalizeCommandGivesByteIdenticalTum) {
    for (const char* m : {"gicp", "secant_plus"}) {
        const std::string common = std::string(" --map ") + Shared("map") + " --method " + m;
        const CliRun f = Cli("localize --flight " + Shared("flight") + common + " --out " +
                             Path(std::string("est_flight_") + m));
        ASSERT_EQ(f.code, 0) << f.output;
        const CliRun b = Cli("localize --bag " + Mcap() + common + " --out " +
                             Path(std::string("est_mcap_") + m));
        ASSERT_EQ(b.code, 0) << b.output;
        const std::string name = std::string("estimate_") + m + ".tum";
        const std::string tum = Read(dir_ / (std::string("est_flight_") + m) / name);
        EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 20) << m;
        EXPECT_EQ(Read(dir_ / (std::string("est_mcap_") + m) / name), tum) << m;
    }
}

TEST_F(McapRoundTrip, SameFlightSameBytesAndForceReplacesOnlyAnMcap) {
    const std::string again = Path("again.mcap");
    ASSERT_EQ(Cli("export --flight " + Shared("flight") + " --format mcap --out " + again).code, 0);
    EXPECT_EQ(Read(again), Read(Mcap()));
    const std::string cmd = "export --flight " + Shared("flight") + " --format mcap --out ";
    bad_input::ExpectRefused(Cli(cmd + again), {again, "--force"});
    EXPECT_EQ(Cli(cmd + again + " --force").code, 0);
    EXPECT_EQ(Read(again), Read(Mcap()));
    const std::string text = Path("notes.txt");
    bad_input::Write(text, "not a recording\n");
    bad_input::ExpectRefused(Cli(cmd + text + " --force"), {text, "not an MCAP recording"});
    EXPECT_EQ(Read(text), "not a recording\n");
}

// --epoch and --no-tf as for the ROS 1 bag: the reader gives the flight's times back bit for bit
// from any epoch, a recording without /tf still reads, and an epoch past a ROS 2 time is refused.
TEST_F(McapRoundTrip, EpochAndNoTfAsTheBagHasThem) {
    const std::string out = Path("epoch_no_tf.mcap");
    ASSERT_EQ(
        Cli("export --flight " + Shared("flight") +
            " --format mcap --compression none --epoch 1234567890.987654321 --no-tf --out " + out)
            .code,
        0);
    const std::string tf_topic("\x03\x00\x00\x00/tf", 7);  // a channel's topic, length first
    EXPECT_EQ(Read(out).find(tf_topic), std::string::npos);
    EXPECT_NE(Read(Mcap("none")).find(tf_topic), std::string::npos);
    EXPECT_NE(Read(out).find("bag_epoch_s: 1234567890.987654321"), std::string::npos);
    sim::FlightReader folder(Shared("flight"));
    sim::McapReader mcap(out);
    ASSERT_EQ(mcap.record().frames, folder.record().frames);
    for (int k = 0; k < folder.record().frames; ++k) {
        EXPECT_EQ(mcap.record().groundtruth[k].t, folder.record().groundtruth[k].t) << k;
    }
    ASSERT_EQ(mcap.record().imu.size(), folder.record().imu.size());
    EXPECT_EQ(mcap.record().imu.back().t, folder.record().imu.back().t);
    const std::string late = Path("late.mcap");
    const CliRun r = Cli("export --flight " + Shared("flight") +
                         " --format mcap --epoch 3000000000 --out " + late);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("a ROS 2 time holds at most 2147483647 s"), std::string::npos)
        << r.output;
    EXPECT_FALSE(std::filesystem::exists(late));
}

// The specification's layout, walked here: magic, Header, data records, DataEnd, summary groups
// pointed at by SummaryOffset records, Footer, magic.
struct Rec {
    std::uint8_t op;
    std::uint64_t at;
    std::string body;
};
template <class T>
T Le(const std::string& s, std::size_t& at) {
    T v;
    std::memcpy(&v, s.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}
std::string Str(const std::string& s, std::size_t& at) {
    const std::uint32_t n = Le<std::uint32_t>(s, at);
    at += n;
    return s.substr(at - n, n);
}
std::vector<Rec> Records(const std::string& s, std::size_t from, std::size_t to) {
    std::vector<Rec> out;
    for (std::size_t at = from; at < to;) {
        Rec r{static_cast<std::uint8_t>(s[at]), at, ""};
        ++at;
        const std::uint64_t n = Le<std::uint64_t>(s, at);
        r.body = s.substr(at, n);
        at += n;
        out.push_back(r);
        if (r.op == 0x02) break;
    }
    return out;
}
std::uint32_t Crc(const std::string& s, std::size_t from, std::size_t n) {
    return static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(s.data() + from), static_cast<uInt>(n)));
}

TEST_F(McapRoundTrip, RecordsAsTheSpecificationLaysThemOut) {
    const std::string f = Read(Mcap("none"));
    const std::string magic("\x89MCAP0\r\n", 8);
    ASSERT_GT(f.size(), 100u);
    ASSERT_EQ(f.substr(0, 8), magic);
    ASSERT_EQ(f.substr(f.size() - 8), magic);
    std::size_t at = f.size() - 8 - 29;
    ASSERT_EQ(f[at], 0x02);
    at += 9;
    const std::uint64_t summary_start = Le<std::uint64_t>(f, at);
    const std::uint64_t summary_offsets = Le<std::uint64_t>(f, at);
    const std::uint32_t summary_crc = Le<std::uint32_t>(f, at);
    EXPECT_EQ(summary_crc, Crc(f, summary_start, f.size() - 8 - 4 - summary_start));

    const std::vector<Rec> data = Records(f, 8, summary_start);
    ASSERT_EQ(data.front().op, 0x01);
    std::size_t p = 0;
    EXPECT_EQ(Str(data.front().body, p), "ros2");
    ASSERT_EQ(data.back().op, 0x0F);
    p = 0;
    EXPECT_EQ(Le<std::uint32_t>(data.back().body, p), Crc(f, 0, data.back().at));
    std::map<std::uint16_t, std::string> topics;
    std::map<std::string, std::uint64_t> counted;
    std::map<std::uint64_t, const Rec*> by_offset;
    for (const Rec& r : data) {
        by_offset[r.at] = &r;
        if (r.op == 0x04) {
            p = 0;
            const std::uint16_t id = Le<std::uint16_t>(r.body, p);
            p += 2;
            topics[id] = Str(r.body, p);
            EXPECT_EQ(Str(r.body, p), "cdr");
            // Metadata (Map<string, string>): the ros2 profile's offered_qos_profiles, latched
            // (transient_local: durability 1) for what is written once.
            const std::string metadata = Str(r.body, p);
            std::size_t q = 0;
            EXPECT_EQ(Str(metadata, q), "offered_qos_profiles") << topics[id];
            const bool once = topics[id] == "/tf_static" || topics[id] == "/spanbench/meta" ||
                              topics[id] == "/ground_truth/path";
            EXPECT_NE(Str(metadata, q).find(once ? "durability: 1\n" : "durability: 2\n"),
                      std::string::npos)
                << topics[id];
        }
        if (r.op != 0x06) continue;
        p = 24;
        const std::uint32_t crc = Le<std::uint32_t>(r.body, p);
        EXPECT_EQ(Str(r.body, p), "");
        const std::uint64_t n = Le<std::uint64_t>(r.body, p);
        EXPECT_EQ(crc, Crc(r.body, p, n));
        for (const Rec& m : Records(r.body, p, p + n)) {
            ASSERT_EQ(m.op, 0x05);
            std::size_t q = 0;
            ++counted[topics.at(Le<std::uint16_t>(m.body, q))];
        }
    }
    const std::size_t imu = sim::FlightReader(Shared("flight")).imu().size();
    const std::map<std::string, std::uint64_t> want = {{"/velodyne_points", 20},
                                                       {"/ground_truth", 20},
                                                       {"/tf", 20},
                                                       {"/imu", imu},
                                                       {"/tf_static", 1},
                                                       {"/spanbench/meta", 1},
                                                       {"/ground_truth/path", 1}};
    EXPECT_EQ(counted, want);

    // Summary: Schema, Channel, Statistics and ChunkIndex groups, one SummaryOffset each.
    const std::vector<Rec> summary = Records(f, summary_start, f.size() - 8);
    std::map<int, int> groups;
    for (const Rec& r : summary) {
        if (r.op != 0x0E) continue;
        EXPECT_GE(r.at, summary_offsets);
        p = 0;
        const int op = static_cast<std::uint8_t>(r.body[p++]);
        const std::uint64_t start = Le<std::uint64_t>(r.body, p),
                            len = Le<std::uint64_t>(r.body, p);
        for (const Rec& g : Records(f, start, start + len)) EXPECT_EQ(g.op, op);
        ++groups[op];
    }
    EXPECT_EQ(groups, (std::map<int, int>{{0x03, 1}, {0x04, 1}, {0x08, 1}, {0x0B, 1}}));
    for (const Rec& r : summary) {
        p = 0;
        if (r.op == 0x0B) {
            EXPECT_EQ(Le<std::uint64_t>(r.body, p), 63 + imu);
            p = 8 + 2 + 4 + 4 + 4 + 4 + 8 + 8 + 4;
            std::map<std::string, std::uint64_t> counts;
            while (p < r.body.size()) {
                const std::uint16_t ch = Le<std::uint16_t>(r.body, p);
                counts[topics.at(ch)] = Le<std::uint64_t>(r.body, p);
            }
            EXPECT_EQ(counts, want);
        }
        if (r.op != 0x08) continue;
        p = 16;
        const std::uint64_t chunk_at = Le<std::uint64_t>(r.body, p);
        ASSERT_TRUE(by_offset.count(chunk_at));
        EXPECT_EQ(by_offset[chunk_at]->op, 0x06);
        EXPECT_EQ(Le<std::uint64_t>(r.body, p), 9 + by_offset[chunk_at]->body.size());
        const std::uint32_t map_bytes = Le<std::uint32_t>(r.body, p);
        for (const std::size_t end = p + map_bytes; p < end;) {
            const std::uint16_t ch = Le<std::uint16_t>(r.body, p);
            const std::uint64_t index_at = Le<std::uint64_t>(r.body, p);
            ASSERT_TRUE(by_offset.count(index_at));
            const Rec& idx = *by_offset[index_at];
            EXPECT_EQ(idx.op, 0x07);
            std::size_t q = 0;
            EXPECT_EQ(Le<std::uint16_t>(idx.body, q), ch);
        }
    }
}

}  // namespace
}  // namespace spanbench::bag_test
