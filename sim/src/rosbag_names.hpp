// What the bag writer and reader share: topic and frame names and the exact conversion between
// a flight's times (doubles, from 0) and stamps (ros::Time, from an epoch). Included only by
// rosbag_*.cpp (the ROS headers stay in those translation units).
#pragma once

#include <ros/time.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "recording_text.hpp"
#include "spanbench/common/data_error.hpp"

namespace spanbench::sim::rosbag_io {

inline constexpr const char* kMetaTopic = "/spanbench/meta";
/// The meta text's last key: the epoch of the bag's stamps, decimal seconds.
inline constexpr const char* kEpochKey = "bag_epoch_s";
inline constexpr const char* kTfTopic = "/tf";
inline constexpr const char* kTfStaticTopic = "/tf_static";
inline constexpr const char* kLidarFrame = "velodyne";
inline constexpr const char* kImuFrame = "imu";
inline constexpr const char* kBodyFrame = "base_link";
inline constexpr const char* kMapFrame = "map";

inline constexpr std::int64_t kNsPerS = recording_text::kNsPerS;
/// One past the last stamp a ros::Time holds (2^32 s).
inline constexpr std::int64_t kStampEndNs = (std::int64_t(1) << 32) * kNsPerS;

/// A time of the flight (a double as "%.9f" text gives it) in whole nanoseconds, through that
/// text so it is exact. Throws io::DataError (naming `where`) at 2^32 s or more either way.
inline std::int64_t TimeNs(double t, const std::string& where) {
    return recording_text::ExactNs(t, 4294967296.0, "ROS", where);
}

/// The stamp of flight time `t`: epoch + t, exact. Throws io::DataError (naming `where`)
/// outside a ROS stamp's range [0, 2^32) s.
inline ros::Time ToRosTime(double t, std::int64_t epoch_ns, const std::string& where) {
    const std::int64_t ns = epoch_ns + TimeNs(t, where);
    if (ns < 0 || ns >= kStampEndNs) {
        char what[160];
        std::snprintf(what, sizeof(what),
                      "time %.9f s after the epoch %lld.%09lld s is outside a ROS stamp's range "
                      "([0, 2^32) s)",
                      t, static_cast<long long>(epoch_ns / kNsPerS),
                      static_cast<long long>(epoch_ns % kNsPerS));
        throw io::DataError(where, 0, what);
    }
    return ros::Time(static_cast<std::uint32_t>(ns / kNsPerS),
                     static_cast<std::uint32_t>(ns % kNsPerS));
}

/// The inverse: the double nearest to "sec.nsec" of stamp − epoch (what strtod of the TUM or
/// CSV text gives).
inline double FromRosTime(const ros::Time& t, std::int64_t epoch_ns = 0) {
    return recording_text::FlightTime(std::int64_t(t.sec) * kNsPerS + std::int64_t(t.nsec),
                                      epoch_ns);
}

}  // namespace spanbench::sim::rosbag_io
