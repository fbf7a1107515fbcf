// spanbench's own decoding of a bag's messages (rosbag_decode.hpp, rosbag_cloud.hpp): a record
// whose length prefixes claim more than it holds is bad input, refused before anything is
// allocated (ROS's deserializer resized a vector to the claimed length first: 2^32 point
// fields, 200 GB, a std::bad_alloc and exit 1).
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rosbag_cloud.hpp"
#include "rosbag_decode.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {
namespace {

namespace fs = std::filesystem;

sensor_msgs::PointCloud2 SmallCloud(double t) {
    sensor_msgs::PointCloud2 c;
    c.header.stamp = ros::Time(t);
    c.header.frame_id = "lidar";
    for (const char* name : {"x", "y", "z"}) {
        sensor_msgs::PointField f;
        f.name = name;
        f.offset = static_cast<std::uint32_t>(4 * c.fields.size());
        f.datatype = sensor_msgs::PointField::FLOAT32;
        f.count = 1;
        c.fields.push_back(f);
    }
    c.height = 1;
    c.width = 2;
    c.point_step = 12;
    c.row_step = 24;
    const float xyz[6] = {1, 2, 3, 4, 5, 6};
    c.data.resize(24);
    std::memcpy(c.data.data(), xyz, 24);
    return c;
}

template <class M>
std::vector<std::uint8_t> Serialize(const M& m) {
    std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(m));
    ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    ros::serialization::serialize(out, m);
    return bytes;
}

// Where a cloud's field count sits: after seq, stamp, frame_id, height and width.
std::size_t FieldCountAt(const sensor_msgs::PointCloud2& c) {
    return 12 + 4 + c.header.frame_id.size() + 8;
}

template <class M>
std::string DecodeError(const std::vector<std::uint8_t>& bytes) {
    try {
        M m;
        rosbag_io::Decode(bytes.data(), bytes.size(), "bag: topic '/c' message 0", &m);
    } catch (const io::DataError& e) {
        return e.what();
    }
    return "";
}

TEST(BagDecode, LengthsBeyondTheRecordAreRefusedBeforeAllocating) {
    const sensor_msgs::PointCloud2 cloud = SmallCloud(100.0);
    const std::vector<std::uint8_t> good = Serialize(cloud);
    sensor_msgs::PointCloud2 back;
    rosbag_io::Decode(good.data(), good.size(), "bag", &back);
    EXPECT_EQ(Serialize(back), good);
    // 2^28 fields claimed in a 100-byte record (ROS resized to 2^28 PointFields first).
    std::vector<std::uint8_t> lying = good;
    const std::uint32_t huge = 1u << 28;
    std::memcpy(&lying[FieldCountAt(cloud)], &huge, 4);
    EXPECT_NE(DecodeError<sensor_msgs::PointCloud2>(lying).find(
                  "bag: topic '/c' message 0: not a sensor_msgs/PointCloud2 (a length of "
                  "268435456 where "),
              std::string::npos)
        << DecodeError<sensor_msgs::PointCloud2>(lying);
    // Its data's length (4 GB claimed), a record cut short, one with bytes after the message.
    lying = good;
    const std::uint32_t data_len = 0xfffffff0u;
    std::memcpy(&lying[good.size() - 1 - 24 - 4], &data_len, 4);
    EXPECT_NE(DecodeError<sensor_msgs::PointCloud2>(lying).find("a length of 4294967280"),
              std::string::npos);
    const std::vector<std::uint8_t> cut(good.begin(), good.end() - 1);
    EXPECT_NE(DecodeError<sensor_msgs::PointCloud2>(cut).find("truncated"), std::string::npos);
    std::vector<std::uint8_t> longer = good;
    longer.push_back(0);
    EXPECT_NE(DecodeError<sensor_msgs::PointCloud2>(longer).find("1 bytes after the message"),
              std::string::npos);
    // Another type's bytes: an IMU message is no cloud.
    sensor_msgs::Imu imu;
    imu.header.frame_id = "imu";
    EXPECT_NE(DecodeError<sensor_msgs::PointCloud2>(Serialize(imu)), "");
    EXPECT_EQ(DecodeError<sensor_msgs::Imu>(Serialize(imu)), "");
}

// What fuzz_bag found in the cloud conversion: a float64 ring of 1e300 (converted to uint16,
// undefined behaviour) and an empty cloud of 4·10⁹ rows of width 0 (walked row by row, 16 s).
TEST(BagDecode, ARingBeyond16BitsIsRefusedAndAnEmptyCloudIsNotWalked) {
    sensor_msgs::PointCloud2 c = SmallCloud(100.0);
    sensor_msgs::PointField ring;
    ring.name = "ring";
    ring.offset = 12;
    ring.datatype = sensor_msgs::PointField::FLOAT64;
    ring.count = 1;
    c.fields.push_back(ring);
    c.point_step = 20;
    c.row_step = 40;
    c.data.assign(40, 0);
    const double huge = 1e300, seven = 7.0;
    std::memcpy(&c.data[12], &seven, 8);
    std::memcpy(&c.data[32], &huge, 8);
    const rosbag_io::CloudLayout layout = rosbag_io::ResolveLayout(c, "bag");
    try {
        rosbag_io::ToScanPoints(c, layout, 100.0, "bag: scan 0");
        ADD_FAILURE() << "a ring of 1e300 was read";
    } catch (const io::DataError& e) {
        EXPECT_NE(std::string(e.what()).find("bag: scan 0: point 1: ring 1000"), std::string::npos)
            << e.what();
    }
    std::memcpy(&c.data[32], &seven, 8);
    EXPECT_EQ(rosbag_io::ToScanPoints(c, layout, 100.0, "bag").at(1).ring, 7);
    c.width = 0;
    c.height = 0xfffff701u;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(
        rosbag_io::ToScanPoints(c, rosbag_io::ResolveLayout(c, "bag"), 100.0, "bag").empty());
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(BagDecode, ABagWhoseCloudClaimsTooManyFieldsIsExit2NotABadAlloc) {
    const fs::path dir =
        fs::temp_directory_path() / ("spanbench_bag_decode_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / "lying.bag").string();
    {
        rosbag::Bag bag(path, rosbag::bagmode::Write);
        for (int i = 0; i < 10; ++i) {
            sensor_msgs::Imu m;
            m.header.stamp = ros::Time(100.0 + 0.01 * i);
            m.header.frame_id = "lidar";
            m.linear_acceleration.z = 9.81;
            bag.write("/imu", m.header.stamp, m);
        }
        for (int k = 0; k < 2; ++k) {
            const sensor_msgs::PointCloud2 c = SmallCloud(100.0 + 0.05 * k);
            bag.write("/cloud", c.header.stamp, c);
            geometry_msgs::PoseStamped p;
            p.header.stamp = c.header.stamp;
            p.pose.orientation.w = 1.0;
            bag.write("/gt", p.header.stamp, p);
        }
    }
    const BagTopics topics{"/cloud", "/imu", "/gt"};
    EXPECT_EQ(BagReader(path, topics).frame_count(), 2);
    // The first cloud's field count, in the file (an uncompressed chunk), claims 2^32 - 16.
    std::ostringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    std::string bytes = text.str();
    const sensor_msgs::PointCloud2 first = SmallCloud(100.0);
    const std::vector<std::uint8_t> message = Serialize(first);
    const std::size_t at = bytes.find(std::string(message.begin(), message.end()));
    ASSERT_NE(at, std::string::npos);
    const std::uint32_t huge = 0xfffffff0u;
    bytes.replace(at + FieldCountAt(first), 4, reinterpret_cast<const char*>(&huge), 4);
    std::ofstream(path, std::ios::binary) << bytes;
    try {
        BagReader reader(path, topics);
        ADD_FAILURE() << "the lying bag was read";
    } catch (const io::DataError& e) {
        EXPECT_NE(
            std::string(e.what()).find(path + ": topic '/cloud' message 0: not a "
                                              "sensor_msgs/PointCloud2 (a length of 4294967280"),
            std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace spanbench::sim
