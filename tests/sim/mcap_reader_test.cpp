// The MCAP reader in process (also in the sanitizer build): hand-made recordings in every
// compression, every cut of one, and the fuzz corpus each read or refused as bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "mcap_recordings.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/sim/mcap.hpp"

namespace spanbench::bag_test {
namespace {

namespace fs = std::filesystem;

const sim::BagTopics kOuster{"/os_cloud_node/points", "/os_cloud_node/imu", "/pose"};

class McapReaderTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("spanbench_mcap_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string Path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

// Reads every frame; true when read, false when refused as bad input (anything else throws).
bool ReadsOrRefuses(const std::string& path, const sim::BagTopics& topics = {}) {
    try {
        sim::McapReader r(path, topics);
        while (r.next_index() < r.record().frames) r.Next();
        return true;
    } catch (const io::DataError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        return false;
    } catch (const config::ConfigError&) {
        return false;
    }
}

TEST_F(McapReaderTest, EveryCompressionReadsTheSameScans) {
    std::vector<std::vector<sim::ScanPoint>> first;
    for (const char* c : {"", "zstd", "lz4"}) {
        WriteRecording(Path("r.mcap"), OusterRecording(1700000100LL * 1000000000LL), c, 500);
        sim::McapReader r(Path("r.mcap"), kOuster);
        ASSERT_EQ(r.record().frames, 3);
        for (int k = 0; k < 3; ++k) {
            const std::vector<sim::ScanPoint> points = r.Next().points;
            ASSERT_EQ(points.size(), 8u);
            if (first.size() < 3) {
                first.push_back(points);
                continue;
            }
            for (std::size_t i = 0; i < points.size(); ++i) {
                EXPECT_EQ(points[i].x, first[k][i].x);
                EXPECT_EQ(points[i].time, first[k][i].time);
            }
        }
    }
}

TEST_F(McapReaderTest, EveryCutOfARecordingIsRefused) {
    WriteRecording(Path("whole.mcap"), OusterRecording(1700000100LL * 1000000000LL), "zstd", 500);
    std::ifstream in(Path("whole.mcap"), std::ios::binary);
    const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(ReadsOrRefuses(Path("whole.mcap"), kOuster));
    for (std::size_t cut = 0; cut < whole.size(); cut += 7) {
        std::ofstream(Path("cut.mcap"), std::ios::binary | std::ios::trunc)
            .write(whole.data(), static_cast<std::streamsize>(cut));
        EXPECT_FALSE(ReadsOrRefuses(Path("cut.mcap"), kOuster)) << cut;
    }
}

TEST_F(McapReaderTest, TheFuzzCorpusReadsOrIsRefused) {
    int read = 0, refused = 0;
    for (const auto& e : fs::directory_iterator(SPANBENCH_SOURCE_DIR "/tests/fuzz/mcap")) {
        (ReadsOrRefuses(e.path().string()) ? read : refused)++;
    }
    EXPECT_GE(read, 6);
    EXPECT_GE(refused, 4);
}

}  // namespace
}  // namespace spanbench::bag_test
