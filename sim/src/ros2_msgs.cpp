// CDR encoding and bounded decoding of the ROS 2 messages, in each definition's field order, and
// their ros2msg schema texts.
#include "ros2_msgs.hpp"

#include "mcap_cdr.hpp"
#include "ros2_parts.hpp"

namespace spanbench::sim::ros2 {
namespace {

using mcap_io::CdrReader;
using mcap_io::CdrWriter;

using parts::Join;
using parts::kHeader;
using parts::kPoint;
using parts::kPose;
using parts::kPoseStamped;
using parts::kQuaternion;
using parts::kTime;
using parts::kVector3;
using parts::PutHeader;
using parts::PutPose;

// The definitions a schema text is made of (the common ones in ros2_parts.hpp).
constexpr const char* kPointField =
    "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
    "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n";
constexpr const char* kPointCloud2 =
    "std_msgs/Header header\nuint32 height\nuint32 width\nsensor_msgs/PointField[] fields\n"
    "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n";
constexpr const char* kImu =
    "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\n"
    "float64[9] orientation_covariance\ngeometry_msgs/Vector3 angular_velocity\n"
    "float64[9] angular_velocity_covariance\ngeometry_msgs/Vector3 linear_acceleration\n"
    "float64[9] linear_acceleration_covariance\n";
constexpr const char* kPoseWithCovariance = "geometry_msgs/Pose pose\nfloat64[36] covariance\n";
constexpr const char* kTwist = "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n";
constexpr const char* kTwistWithCovariance = "geometry_msgs/Twist twist\nfloat64[36] covariance\n";
constexpr const char* kOdometry =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
    "geometry_msgs/TwistWithCovariance twist\n";
constexpr const char* kTransform =
    "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n";
constexpr const char* kTransformStamped =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n";
constexpr const char* kTFMessage = "geometry_msgs/TransformStamped[] transforms\n";
constexpr const char* kString = "string data\n";

Header GetHeader(CdrReader& r) {
    Header h;
    const std::int32_t sec = r.Get<std::int32_t>();
    const std::uint32_t nsec = r.Get<std::uint32_t>();
    if (nsec >= kNsPerS) r.Fail("stamp nanosec " + std::to_string(nsec) + " is not below 10^9");
    h.stamp_ns = std::int64_t(sec) * kNsPerS + nsec;
    h.frame_id = r.Str();
    return h;
}
Pose GetPose(CdrReader& r) {
    Pose p;
    r.F64(p.position.data(), 3);
    r.F64(p.orientation.data(), 4);
    return p;
}

}  // namespace

#define SPANBENCH_SCHEMA(Type, name, ...) \
    template <>                           \
    const char* SchemaName<Type>() {      \
        return name;                      \
    }                                     \
    template <>                           \
    std::string SchemaText<Type>() {      \
        return Join(__VA_ARGS__);         \
    }
SPANBENCH_SCHEMA(PointCloud2, "sensor_msgs/msg/PointCloud2", kPointCloud2,
                 {{"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"sensor_msgs/PointField", kPointField}})
SPANBENCH_SCHEMA(Imu, "sensor_msgs/msg/Imu", kImu,
                 {{"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"geometry_msgs/Quaternion", kQuaternion},
                  {"geometry_msgs/Vector3", kVector3}})
SPANBENCH_SCHEMA(Odometry, "nav_msgs/msg/Odometry", kOdometry,
                 {{"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"geometry_msgs/PoseWithCovariance", kPoseWithCovariance},
                  {"geometry_msgs/Pose", kPose},
                  {"geometry_msgs/Point", kPoint},
                  {"geometry_msgs/Quaternion", kQuaternion},
                  {"geometry_msgs/TwistWithCovariance", kTwistWithCovariance},
                  {"geometry_msgs/Twist", kTwist},
                  {"geometry_msgs/Vector3", kVector3}})
SPANBENCH_SCHEMA(PoseStamped, "geometry_msgs/msg/PoseStamped", kPoseStamped,
                 {{"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"geometry_msgs/Pose", kPose},
                  {"geometry_msgs/Point", kPoint},
                  {"geometry_msgs/Quaternion", kQuaternion}})
SPANBENCH_SCHEMA(TFMessage, "tf2_msgs/msg/TFMessage", kTFMessage,
                 {{"geometry_msgs/TransformStamped", kTransformStamped},
                  {"std_msgs/Header", kHeader},
                  {"builtin_interfaces/Time", kTime},
                  {"geometry_msgs/Transform", kTransform},
                  {"geometry_msgs/Vector3", kVector3},
                  {"geometry_msgs/Quaternion", kQuaternion}})
SPANBENCH_SCHEMA(String, "std_msgs/msg/String", kString, {})
#undef SPANBENCH_SCHEMA

std::string Encode(const PointCloud2& m) {
    CdrWriter w;
    PutHeader(w, m.header);
    w.Put(m.height).Put(m.width).Put(static_cast<std::uint32_t>(m.fields.size()));
    for (const PointField& f : m.fields) w.Str(f.name).Put(f.offset).Put(f.datatype).Put(f.count);
    w.Put(std::uint8_t(m.is_bigendian)).Put(m.point_step).Put(m.row_step);
    w.Put(static_cast<std::uint32_t>(m.data.size())).Raw(m.data.data(), m.data.size());
    w.Put(std::uint8_t(m.is_dense));
    return std::move(w.str());
}
std::string Encode(const Imu& m) {
    CdrWriter w;
    PutHeader(w, m.header);
    w.F64(m.orientation.data(), 4).F64(m.orientation_covariance.data(), 9);
    w.F64(m.angular_velocity.data(), 3).F64(m.angular_velocity_covariance.data(), 9);
    w.F64(m.linear_acceleration.data(), 3).F64(m.linear_acceleration_covariance.data(), 9);
    return std::move(w.str());
}
std::string Encode(const Odometry& m) {
    CdrWriter w;
    PutHeader(w, m.header);
    w.Str(m.child_frame_id);
    PutPose(w, m.pose);
    w.F64(m.pose_covariance.data(), 36).F64(m.linear.data(), 3).F64(m.angular.data(), 3);
    w.F64(m.twist_covariance.data(), 36);
    return std::move(w.str());
}
std::string Encode(const PoseStamped& m) {
    CdrWriter w;
    PutHeader(w, m.header);
    PutPose(w, m.pose);
    return std::move(w.str());
}
std::string Encode(const TFMessage& m) {
    CdrWriter w;
    w.Put(static_cast<std::uint32_t>(m.transforms.size()));
    for (const TransformStamped& t : m.transforms) {
        PutHeader(w, t.header);
        w.Str(t.child_frame_id).F64(t.translation.data(), 3).F64(t.rotation.data(), 4);
    }
    return std::move(w.str());
}
std::string Encode(const String& m) {
    CdrWriter w;
    w.Str(m.data);
    return std::move(w.str());
}

void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, PointCloud2* m) {
    CdrReader r(d, n, where, SchemaName<PointCloud2>());
    m->header = GetHeader(r);
    m->height = r.Get<std::uint32_t>();
    m->width = r.Get<std::uint32_t>();
    m->fields.resize(r.Count(4 + 4 + 1 + 4));  // name, offset, datatype, count
    for (PointField& f : m->fields) {
        f.name = r.Str();
        f.offset = r.Get<std::uint32_t>();
        f.datatype = r.Get<std::uint8_t>();
        f.count = r.Get<std::uint32_t>();
    }
    m->is_bigendian = r.Get<std::uint8_t>() != 0;
    m->point_step = r.Get<std::uint32_t>();
    m->row_step = r.Get<std::uint32_t>();
    const std::uint32_t bytes = r.Count(1);
    const std::uint8_t* p = r.Take(bytes);
    m->data.assign(p, p + bytes);
    m->is_dense = r.Get<std::uint8_t>() != 0;
    r.End();
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, Imu* m) {
    CdrReader r(d, n, where, SchemaName<Imu>());
    m->header = GetHeader(r);
    r.F64(m->orientation.data(), 4);
    r.F64(m->orientation_covariance.data(), 9);
    r.F64(m->angular_velocity.data(), 3);
    r.F64(m->angular_velocity_covariance.data(), 9);
    r.F64(m->linear_acceleration.data(), 3);
    r.F64(m->linear_acceleration_covariance.data(), 9);
    r.End();
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, Odometry* m) {
    CdrReader r(d, n, where, SchemaName<Odometry>());
    m->header = GetHeader(r);
    m->child_frame_id = r.Str();
    m->pose = GetPose(r);
    r.F64(m->pose_covariance.data(), 36);
    r.F64(m->linear.data(), 3);
    r.F64(m->angular.data(), 3);
    r.F64(m->twist_covariance.data(), 36);
    r.End();
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, PoseStamped* m) {
    CdrReader r(d, n, where, SchemaName<PoseStamped>());
    m->header = GetHeader(r);
    m->pose = GetPose(r);
    r.End();
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, TFMessage* m) {
    CdrReader r(d, n, where, SchemaName<TFMessage>());
    m->transforms.resize(r.Count(8 + 4 + 4 + 56));  // stamp, two strings, 7 doubles
    for (TransformStamped& t : m->transforms) {
        t.header = GetHeader(r);
        t.child_frame_id = r.Str();
        r.F64(t.translation.data(), 3);
        r.F64(t.rotation.data(), 4);
    }
    r.End();
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, String* m) {
    CdrReader r(d, n, where, SchemaName<String>());
    m->data = r.Str();
    r.End();
}

}  // namespace spanbench::sim::ros2
