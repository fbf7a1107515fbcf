// What the ROS 2 messages' CDR encoders and ros2msg schema texts share: the definitions of the
// common types a schema text is made of, how a schema text joins its dependencies, and the CDR of
// a Header and a Pose. Included only by ros2_*.cpp.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include "mcap_cdr.hpp"
#include "ros2_msgs.hpp"

namespace spanbench::sim::ros2::parts {

inline constexpr const char* kTime = "int32 sec\nuint32 nanosec\n";
inline constexpr const char* kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
inline constexpr const char* kVector3 = "float64 x\nfloat64 y\nfloat64 z\n";
inline constexpr const char* kPoint = "float64 x\nfloat64 y\nfloat64 z\n";
inline constexpr const char* kQuaternion = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
inline constexpr const char* kPose =
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n";
inline constexpr const char* kPoseStamped = "std_msgs/Header header\ngeometry_msgs/Pose pose\n";

/// A full ros2msg definition: the type's fields, then each type it uses after a line of '='
/// and "MSG: pkg/Type".
inline std::string Join(const char* main,
                        std::initializer_list<std::pair<const char*, const char*>> deps) {
    std::string s = main;
    for (const auto& [name, text] : deps) {
        s += std::string(80, '=') + "\nMSG: " + name + "\n" + text;
    }
    return s;
}

inline void PutHeader(mcap_io::CdrWriter& w, const Header& h) {
    const std::int64_t sec = h.stamp_ns / kNsPerS;
    w.Put(static_cast<std::int32_t>(sec)).Put(static_cast<std::uint32_t>(h.stamp_ns % kNsPerS));
    w.Str(h.frame_id);
}
inline void PutPose(mcap_io::CdrWriter& w, const Pose& p) {
    w.F64(p.position.data(), 3).F64(p.orientation.data(), 4);
}

}  // namespace spanbench::sim::ros2::parts
