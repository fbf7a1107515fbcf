// Small ROS 2 recordings as others make them, written with the project's MCAP writer (the
// MCAP suites and the in-process reader test share them).
#pragma once

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "mcap_writer.hpp"
#include "ros2_msgs.hpp"

namespace spanbench::bag_test {

/// One topic of a hand-made recording: its schema name and CDR messages by stamp (ns).
struct Topic {
    std::string name, schema;
    std::vector<std::pair<std::int64_t, std::string>> messages;
};

/// Writes `topics` as one MCAP file (schema text: the name; messages interleaved by stamp).
inline void WriteRecording(const std::string& path, const std::vector<Topic>& topics,
                           const std::string& compression = "",
                           std::uint64_t chunk_bytes = 1 << 20) {
    std::ofstream out(path, std::ios::binary);
    sim::mcap_io::McapWriter w(out, compression, chunk_bytes);
    std::vector<std::tuple<std::int64_t, std::uint16_t, const std::string*>> all;
    for (const Topic& t : topics) {
        const std::uint16_t ch =
            w.AddChannel(w.AddSchema(t.schema, "ros2msg", t.schema + "\n"), t.name, "cdr");
        for (const auto& [ns, data] : t.messages) all.emplace_back(ns, ch, &data);
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    for (const auto& [ns, ch, data] : all) w.AddMessage(ch, std::uint64_t(ns), *data);
    w.Close();
}

/// An Ouster-like recording: three 8-point scans at 10 Hz from `t0_ns` (x y z float32,
/// reflectivity uint16, ring uint8, t uint32 ns, frame os_sensor), IMU at 100 Hz in os_imu
/// (/tf_static puts it 5 cm above the sensor), geometry_msgs PoseStamped truth on /pose.
inline std::vector<Topic> OusterRecording(std::int64_t t0_ns) {
    namespace r2 = sim::ros2;
    Topic cloud{"/os_cloud_node/points", "sensor_msgs/msg/PointCloud2", {}};
    Topic imu{"/os_cloud_node/imu", "sensor_msgs/msg/Imu", {}};
    Topic pose{"/pose", "geometry_msgs/msg/PoseStamped", {}};
    Topic tf{"/tf_static", "tf2_msgs/msg/TFMessage", {}};
    for (int k = 0; k < 3; ++k) {
        r2::PointCloud2 c;
        c.header = {t0_ns + k * 100000000LL, "os_sensor"};
        c.fields = {{"x", 0, 7, 1},
                    {"y", 4, 7, 1},
                    {"z", 8, 7, 1},
                    {"t", 12, 6, 1},
                    {"reflectivity", 16, 4, 1},
                    {"ring", 18, 2, 1}};
        c.height = 1;
        c.width = 8;
        c.point_step = 20;
        c.row_step = 160;
        c.data.assign(160, 0);
        for (int i = 0; i < 8; ++i) {
            const float xyz[3] = {10.0f + i, 0.5f * i, 2.0f};
            const std::uint32_t t = 1000000u * i;
            const std::uint16_t refl = 100 + i;
            const std::uint8_t ring = i % 4;
            std::uint8_t* p = c.data.data() + 20 * i;
            std::memcpy(p, xyz, 12);
            std::memcpy(p + 12, &t, 4);
            std::memcpy(p + 16, &refl, 2);
            std::memcpy(p + 18, &ring, 1);
        }
        cloud.messages.emplace_back(c.header.stamp_ns, r2::Encode(c));
        r2::PoseStamped ps;
        ps.header = {c.header.stamp_ns, "map"};
        ps.pose.position = {1.0 * k, 0.0, 10.0};
        pose.messages.emplace_back(ps.header.stamp_ns, r2::Encode(ps));
    }
    for (int i = 0; i < 30; ++i) {
        r2::Imu m;
        m.header = {t0_ns - 50000000LL + i * 10000000LL, "os_imu"};
        m.linear_acceleration = {0.0, 0.0, 9.81};
        imu.messages.emplace_back(m.header.stamp_ns, r2::Encode(m));
    }
    r2::TFMessage statics;
    r2::TransformStamped t;
    t.header = {t0_ns, "os_sensor"};
    t.child_frame_id = "os_imu";
    t.translation = {0.0, 0.0, 0.05};
    statics.transforms.push_back(t);
    tf.messages.emplace_back(t0_ns, r2::Encode(statics));
    return {cloud, imu, pose, tf};
}

}  // namespace spanbench::bag_test
