// The viewing messages (visualization_msgs/msg/MarkerArray, nav_msgs/msg/Path): their ros2msg
// schema texts, with every type they use, and their CDR encoding in each definition's field
// order. Written only (no reader needs them back).
#include "mcap_cdr.hpp"
#include "ros2_msgs.hpp"
#include "ros2_parts.hpp"

namespace spanbench::sim::ros2 {
namespace {

using mcap_io::CdrWriter;
using namespace parts;

// visualization_msgs/msg/Marker as ROS 2 Humble and later define it (the texture and mesh
// fields included: a reader decodes by this text, and `ros2 bag play` by its own definition).
constexpr const char* kMarker =
    "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
    "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
    "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n"
    "int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
    "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
    "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n"
    "builtin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\n"
    "std_msgs/ColorRGBA[] colors\nstring texture_resource\nsensor_msgs/CompressedImage texture\n"
    "visualization_msgs/UVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\n"
    "visualization_msgs/MeshFile mesh_file\nbool mesh_use_embedded_materials\n";
constexpr const char* kMarkerArray = "visualization_msgs/Marker[] markers\n";
constexpr const char* kColorRGBA = "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n";
constexpr const char* kDuration = "int32 sec\nuint32 nanosec\n";
constexpr const char* kCompressedImage = "std_msgs/Header header\nstring format\nuint8[] data\n";
constexpr const char* kUVCoordinate = "float32 u\nfloat32 v\n";
constexpr const char* kMeshFile = "string filename\nuint8[] data\n";
constexpr const char* kPath = "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n";

void PutColor(CdrWriter& w, const ColorRGBA& c) { w.Put(c.r).Put(c.g).Put(c.b).Put(c.a); }

void PutMarker(CdrWriter& w, const Marker& m) {
    PutHeader(w, m.header);
    w.Str(m.ns).Put(m.id).Put(m.type).Put(std::int32_t(0));  // action ADD
    PutPose(w, m.pose);
    w.F64(m.scale.data(), 3);
    PutColor(w, m.color);
    w.Put(std::int32_t(0)).Put(std::uint32_t(0));  // lifetime 0: forever
    w.Put(std::uint8_t(0));                        // frame_locked
    w.Put(static_cast<std::uint32_t>(m.points.size()));
    for (const std::array<double, 3>& p : m.points) w.F64(p.data(), 3);
    w.Put(std::uint32_t(0));  // colors: none (all in `color`)
    w.Str("");                // texture_resource
    PutHeader(w, Header{});   // texture: an empty CompressedImage
    w.Str("").Put(std::uint32_t(0));
    w.Put(std::uint32_t(0));          // uv_coordinates
    w.Str("").Str("");                // text, mesh_resource
    w.Str("").Put(std::uint32_t(0));  // mesh_file: filename, data
    w.Put(std::uint8_t(0));           // mesh_use_embedded_materials
}

}  // namespace

template <>
const char* SchemaName<MarkerArray>() {
    return "visualization_msgs/msg/MarkerArray";
}
template <>
std::string SchemaText<MarkerArray>() {
    return Join(kMarkerArray, {{"visualization_msgs/Marker", kMarker},
                               {"std_msgs/Header", kHeader},
                               {"builtin_interfaces/Time", kTime},
                               {"geometry_msgs/Pose", kPose},
                               {"geometry_msgs/Point", kPoint},
                               {"geometry_msgs/Quaternion", kQuaternion},
                               {"geometry_msgs/Vector3", kVector3},
                               {"std_msgs/ColorRGBA", kColorRGBA},
                               {"builtin_interfaces/Duration", kDuration},
                               {"sensor_msgs/CompressedImage", kCompressedImage},
                               {"visualization_msgs/UVCoordinate", kUVCoordinate},
                               {"visualization_msgs/MeshFile", kMeshFile}});
}
template <>
const char* SchemaName<Path>() {
    return "nav_msgs/msg/Path";
}
template <>
std::string SchemaText<Path>() {
    return Join(kPath, {{"std_msgs/Header", kHeader},
                        {"builtin_interfaces/Time", kTime},
                        {"geometry_msgs/PoseStamped", kPoseStamped},
                        {"geometry_msgs/Pose", kPose},
                        {"geometry_msgs/Point", kPoint},
                        {"geometry_msgs/Quaternion", kQuaternion}});
}

std::string Encode(const MarkerArray& m) {
    CdrWriter w;
    w.Put(static_cast<std::uint32_t>(m.markers.size()));
    for (const Marker& marker : m.markers) PutMarker(w, marker);
    return std::move(w.str());
}

std::string Encode(const Path& m) {
    CdrWriter w;
    PutHeader(w, m.header);
    w.Put(static_cast<std::uint32_t>(m.poses.size()));
    for (const PoseStamped& p : m.poses) {
        PutHeader(w, p.header);
        PutPose(w, p.pose);
    }
    return std::move(w.str());
}

}  // namespace spanbench::sim::ros2
