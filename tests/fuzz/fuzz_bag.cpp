// libFuzzer target: spanbench's own decoding of a ROS 1 bag's messages. The bag's records are
// read by Debian's rosbag_storage, which this build cannot instrument; what spanbench does with
// a record's bytes is fuzzed here: the bounded deserialization (rosbag_decode.hpp), then the
// meaning of each message as BagReader takes it. The first byte picks the message type (mod 6:
// PointCloud2, Imu, Odometry, PoseStamped, TFMessage, the /spanbench/meta String), the rest is
// the serialized message, as a bag record's data holds it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "rosbag_cloud.hpp"
#include "rosbag_decode.hpp"
#include "rosbag_names.hpp"

namespace {

using namespace spanbench::sim::rosbag_io;

const std::string kWhere = "fuzz.bag: topic '/t' message 0";

template <class M>
M Message(const std::uint8_t* data, std::size_t size) {
    M m;
    Decode(data, size, kWhere, &m);
    return m;
}

void Read(int type, const std::uint8_t* data, std::size_t size) {
    switch (type) {
        case 0: {
            const auto cloud = Message<sensor_msgs::PointCloud2>(data, size);
            const CloudLayout layout = ResolveLayout(cloud, kWhere);
            const auto points =
                ToScanPoints(cloud, layout, FromRosTime(cloud.header.stamp), kWhere);
            if (points.size() > std::size_t(cloud.width) * cloud.height) {
                spanbench::fuzz::Finding("more points than the cloud holds");
            }
            CheckPointTimes(points, 0.1, "fuzz.bag", "topic '/t': scan 0");
            break;
        }
        case 1: {
            const auto imu = Message<sensor_msgs::Imu>(data, size);
            const spanbench::sim::ImuRecord r = ImuSample(imu, kWhere);
            if (!r.gyro.allFinite() || !r.accel.allFinite()) {
                spanbench::fuzz::Finding("a non-finite IMU sample accepted");
            }
            break;
        }
        case 2: {
            const auto odom = Message<nav_msgs::Odometry>(data, size);
            const auto p = PoseSample(FromRosTime(odom.header.stamp), odom.pose.pose, kWhere);
            if (!p.T.matrix().allFinite()) spanbench::fuzz::Finding("a non-finite pose accepted");
            break;
        }
        case 3: {
            const auto ps = Message<geometry_msgs::PoseStamped>(data, size);
            const auto p = PoseSample(FromRosTime(ps.header.stamp), ps.pose, kWhere);
            if (!p.T.matrix().allFinite()) spanbench::fuzz::Finding("a non-finite pose accepted");
            break;
        }
        case 4:
            Message<tf2_msgs::TFMessage>(data, size);
            break;
        default: {
            std::int64_t epoch_ns = -1;
            MetaSetup(Message<std_msgs::String>(data, size).data, "fuzz.bag:/spanbench/meta",
                      &epoch_ns);
            if (epoch_ns < 0 || epoch_ns >= kStampEndNs) {
                spanbench::fuzz::Finding("an epoch outside a ROS stamp's range accepted");
            }
            break;
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    spanbench::fuzz::ExpectCleanRead("fuzz.bag", [&] { Read(data[0] % 6, data + 1, size - 1); });
    return 0;
}
