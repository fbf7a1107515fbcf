// The ROS 2 messages a spanbench MCAP recording holds, as plain structs (no ROS header): their
// CDR encoding and bounded decoding, their `ros2msg` schema text, and what the reader makes of
// them (scan points, poses, the flight's set-up). Included only by mcap_*.cpp, ros2_*.cpp and
// the MCAP fuzz target.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::sim::ros2 {

struct Header {
    std::int64_t stamp_ns = 0;  ///< builtin_interfaces/Time as nanoseconds (sec >= 0 on write)
    std::string frame_id;
};
struct PointField {
    enum : std::uint8_t { kInt8 = 1, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
    std::string name;
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;
    std::uint32_t count = 1;
};
struct PointCloud2 {
    Header header;
    std::uint32_t height = 0, width = 0;
    std::vector<PointField> fields;
    bool is_bigendian = false;
    std::uint32_t point_step = 0, row_step = 0;
    std::vector<std::uint8_t> data;
    bool is_dense = true;
};
struct Pose {
    std::array<double, 3> position{};
    std::array<double, 4> orientation{0, 0, 0, 1};  ///< x y z w
};
struct Imu {
    Header header;
    std::array<double, 4> orientation{0, 0, 0, 1};
    std::array<double, 9> orientation_covariance{};
    std::array<double, 3> angular_velocity{};
    std::array<double, 9> angular_velocity_covariance{};
    std::array<double, 3> linear_acceleration{};
    std::array<double, 9> linear_acceleration_covariance{};
};
struct Odometry {
    Header header;
    std::string child_frame_id;
    Pose pose;
    std::array<double, 36> pose_covariance{};
    std::array<double, 3> linear{}, angular{};
    std::array<double, 36> twist_covariance{};
};
struct PoseStamped {
    Header header;
    Pose pose;
};
struct TransformStamped {
    Header header;
    std::string child_frame_id;
    std::array<double, 3> translation{};
    std::array<double, 4> rotation{0, 0, 0, 1};
};
struct TFMessage {
    std::vector<TransformStamped> transforms;
};
struct String {
    std::string data;
};
// For viewing (Foxglove, RViz): the map as markers, trajectories as paths.
struct ColorRGBA {
    float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};
/// visualization_msgs/msg/Marker with what a LINE_STRIP or a CUBE uses (an ADD that lasts
/// forever); the texture, UV, text and mesh fields are written empty.
struct Marker {
    enum : std::int32_t { kCube = 1, kLineStrip = 4, kLineList = 5 };
    Header header;
    std::string ns;
    std::int32_t id = 0, type = kCube;
    Pose pose;
    std::array<double, 3> scale{1, 1, 1};  ///< a line's width is scale[0]
    ColorRGBA color;
    std::vector<std::array<double, 3>> points;
};
struct MarkerArray {
    std::vector<Marker> markers;
};
struct Path {
    Header header;
    std::vector<PoseStamped> poses;
};

/// The schema names ("sensor_msgs/msg/PointCloud2") and full `ros2msg` definitions (the type's
/// fields, then each type it uses after a line of '=' and "MSG: pkg/Type").
template <class M>
const char* SchemaName();
template <class M>
std::string SchemaText();

/// CDR_LE bytes of a message, encapsulation header first.
std::string Encode(const PointCloud2& m);
std::string Encode(const Imu& m);
std::string Encode(const Odometry& m);
std::string Encode(const PoseStamped& m);
std::string Encode(const TFMessage& m);
std::string Encode(const String& m);
std::string Encode(const MarkerArray& m);
std::string Encode(const Path& m);

/// The message CDR `data` holds into `*out`; throws io::DataError naming `where` ("f.mcap:
/// topic '/x' message N") on bytes that are not one.
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, PointCloud2* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, Imu* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, Odometry* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, PoseStamped* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, TFMessage* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where, String* out);

/// A time of the flight (a double as "%.9f" text gives it) in whole nanoseconds, exactly.
/// Throws io::DataError naming `where` at 2^31 s or more either way.
std::int64_t TimeNs(double t, const std::string& where);
/// The inverse of epoch + TimeNs: the double nearest to "sec.nsec" of `ns` - `epoch_ns`.
double FlightTime(std::int64_t ns, std::int64_t epoch_ns);

/// The fields a scan is made from (-1 = absent), by the names the common drivers write
/// (Velodyne, Ouster, Hesai, Livox); throws io::DataError naming `where` and the field when x,
/// y or z is missing, a field lies outside the point or is no number, or the data is short.
struct CloudLayout {
    int x = -1, y = -1, z = -1, intensity = -1, ring = -1, time = -1;
    enum class Time { kNone, kSeconds, kNanoseconds, kAbsoluteSeconds } time_kind = Time::kNone;
};
CloudLayout ResolveLayout(const PointCloud2& cloud, const std::string& where);
/// The cloud's points with finite x y z in row order (intensity, ring, time 0 when absent);
/// `stamp` is the header stamp in seconds (for absolute point times).
std::vector<ScanPoint> ToScanPoints(const PointCloud2& cloud, const CloudLayout& layout,
                                    double stamp, const std::string& where);
/// Throws io::DataError naming `file` and `scan` unless every point's time is finite and
/// within 1.5 scan periods of the scan start.
void CheckPointTimes(const std::vector<ScanPoint>& points, double scan_period_s,
                     const std::string& file, const std::string& scan);

/// A pose at `t`, built as io::ParseTumLine builds it from its text (bit for bit for an
/// export); throws io::DataError naming `where` on a non-finite or non-unit pose.
io::StampedPose PoseSample(double t, const Pose& p, const std::string& where);
/// The set-up (scan period, mounts, world, wire gaps) from a /spanbench/meta text and the
/// epoch its last key bag_epoch_s gives (0 without it); throws config::ConfigError or
/// io::DataError naming `where`.
FlightRecord MetaSetup(const std::string& text, const std::string& where, std::int64_t* epoch_ns);

inline constexpr const char* kEpochKey = "bag_epoch_s";
inline constexpr std::int64_t kNsPerS = 1000000000;
/// "1700000000.000000000".
std::string FormatEpoch(std::int64_t epoch_ns);

}  // namespace spanbench::sim::ros2
