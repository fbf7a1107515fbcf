// What the bag writer and reader share: topic and frame names and the exact double <-> ros::Time
// conversion. Included only by rosbag_*.cpp (the ROS headers stay in those translation units).
#pragma once

#include <ros/time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "spanbench/common/data_error.hpp"

namespace spanbench::sim::rosbag_io {

inline constexpr const char* kMetaTopic = "/spanbench/meta";
inline constexpr const char* kTfTopic = "/tf";
inline constexpr const char* kTfStaticTopic = "/tf_static";
inline constexpr const char* kLidarFrame = "velodyne";
inline constexpr const char* kImuFrame = "imu";
inline constexpr const char* kBodyFrame = "base_link";
inline constexpr const char* kMapFrame = "map";

/// A stamp of the flight (a double as "%.9f" text gives it) as seconds + nanoseconds, through
/// that text so it is exact. Throws io::DataError (naming `where`) outside [0, 2^32) s.
inline ros::Time ToRosTime(double t, const std::string& where) {
    if (!(t >= 0.0 && t < 4294967295.0)) {
        throw io::DataError(where, 0,
                            "time " + std::to_string(t) + " s is outside a ROS stamp's range");
    }
    char text[64];
    std::snprintf(text, sizeof(text), "%.9f", t);
    const char* dot = std::strchr(text, '.');
    return ros::Time(static_cast<std::uint32_t>(std::strtoul(text, nullptr, 10)),
                     static_cast<std::uint32_t>(std::strtoul(dot + 1, nullptr, 10)));
}

/// The inverse: the double nearest to "sec.nsec" (what strtod of the TUM or CSV text gives).
inline double FromRosTime(const ros::Time& t) {
    char text[64];
    std::snprintf(text, sizeof(text), "%u.%09u", t.sec, t.nsec);
    return std::strtod(text, nullptr);
}

}  // namespace spanbench::sim::rosbag_io
