// ExportMcap: a recorded flight as a ROS 2 recording, messages in stamp order as the ROS 1
// export interleaves them.
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mcap_bytes.hpp"
#include "mcap_writer.hpp"
#include "recording_text.hpp"
#include "ros2_msgs.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/sim/mcap.hpp"

namespace spanbench::sim {
namespace {

using namespace ros2;
namespace fs = std::filesystem;

constexpr const char* kLidarFrame = "velodyne";
constexpr const char* kImuFrame = "imu";
constexpr const char* kBodyFrame = "base_link";
constexpr const char* kMapFrame = "map";

TransformStamped Stamped(std::int64_t ns, const char* parent, const char* child,
                         const Eigen::Isometry3d& T) {
    const Eigen::Quaterniond q(T.rotation());
    TransformStamped t;
    t.header = {ns, parent};
    t.child_frame_id = child;
    t.translation = {T.translation().x(), T.translation().y(), T.translation().z()};
    t.rotation = {q.x(), q.y(), q.z(), q.w()};
    return t;
}

// The Velodyne driver's PointcloudXYZIRT layout, packed: 22 bytes a point.
PointCloud2 ToCloud(const RecordedFrame& f, std::int64_t ns) {
    PointCloud2 c;
    c.header = {ns, kLidarFrame};
    const std::pair<const char*, std::uint8_t> fields[] = {
        {"x", PointField::kFloat32},   {"y", PointField::kFloat32},
        {"z", PointField::kFloat32},   {"intensity", PointField::kFloat32},
        {"ring", PointField::kUint16}, {"time", PointField::kFloat32}};
    std::uint32_t offset = 0;
    for (const auto& [name, type] : fields) {
        c.fields.push_back({name, offset, type, 1});
        offset += type == PointField::kUint16 ? 2 : 4;
    }
    c.point_step = offset;
    c.height = 1;
    c.width = static_cast<std::uint32_t>(f.points.size());
    c.row_step = c.point_step * c.width;
    c.data.resize(c.row_step);
    std::uint8_t* out = c.data.data();
    for (const ScanPoint& p : f.points) {
        std::memcpy(out + 0, &p.x, 4);
        std::memcpy(out + 4, &p.y, 4);
        std::memcpy(out + 8, &p.z, 4);
        std::memcpy(out + 12, &p.intensity, 4);
        std::memcpy(out + 16, &p.ring, 2);
        std::memcpy(out + 18, &p.time, 4);
        out += c.point_step;
    }
    return c;
}

// Ground truth at scan k: the pose as groundtruth.tum holds it, the twist (child frame) by
// forward differences to the next scan (backward at the last).
Odometry ToOdometry(const std::vector<std::array<double, 8>>& rows,
                    const std::vector<io::StampedPose>& gt, std::size_t k, std::int64_t ns) {
    Odometry o;
    o.header = {ns, kMapFrame};
    o.child_frame_id = kLidarFrame;
    const std::array<double, 8>& r = rows[k];
    o.pose.position = {r[1], r[2], r[3]};
    o.pose.orientation = {r[4], r[5], r[6], r[7]};
    if (gt.size() > 1) {
        const std::size_t a = k + 1 < gt.size() ? k : k - 1, b = a + 1;
        const double dt = gt[b].t - gt[a].t;
        const Eigen::Vector3d v =
            gt[k].T.rotation().transpose() * (gt[b].T.translation() - gt[a].T.translation()) / dt;
        const Eigen::AngleAxisd w(gt[a].T.rotation().transpose() * gt[b].T.rotation());
        const Eigen::Vector3d omega = w.axis() * w.angle() / dt;
        o.linear = {v.x(), v.y(), v.z()};
        o.angular = {omega.x(), omega.y(), omega.z()};
    }
    return o;
}

// The per-sample variance of the IMU's white noise as the simulator draws it: σ = v·N·√rate
// (N the noise density, v the vibration multiplier), per axis, the axes independent.
Imu ToImu(const ImuRecord& r, const ImuConfig& c, std::int64_t ns) {
    Imu m;
    m.header = {ns, kImuFrame};
    m.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
    const double g = c.vibration_multiplier * c.gyroscope_noise_density;
    const double a = c.vibration_multiplier * c.accelerometer_noise_density;
    for (int i = 0; i < 3; ++i) {
        m.angular_velocity_covariance[4 * i] = g * g * c.rate_hz;
        m.linear_acceleration_covariance[4 * i] = a * a * c.rate_hz;
    }
    m.angular_velocity = {r.gyro.x(), r.gyro.y(), r.gyro.z()};
    m.linear_acceleration = {r.accel.x(), r.accel.y(), r.accel.z()};
    return m;
}

// The ros2 profile's offered_qos_profiles (rosbag2's YAML with its integer enums): reliable, keep
// last; `latched` ones transient_local (a late subscriber of `ros2 bag play` still gets them),
// the others volatile.
std::map<std::string, std::string> Qos(bool latched) {
    const std::string unset = ":\n    sec: 0\n    nsec: 0\n";  // a duration of 0: the default
    return {{"offered_qos_profiles",
             std::string("- history: 1\n  depth: ") + (latched ? "1" : "10") +
                 "\n  reliability: 1\n  durability: " + (latched ? "1" : "2") + "\n  deadline" +
                 unset + "  lifespan" + unset + "  liveliness: 1\n  liveliness_lease_duration" +
                 unset + "  avoid_ros_namespace_conventions: false"}};
}

Pose ToPose(const Eigen::Isometry3d& T) {
    const Eigen::Quaterniond q(T.rotation());
    Pose p;
    p.position = {T.translation().x(), T.translation().y(), T.translation().z()};
    p.orientation = {q.x(), q.y(), q.z(), q.w()};
    return p;
}

// The map for viewing: a LINE_STRIP along each wire, a translucent CUBE around each tower.
MarkerArray WireMarkers(const McapMapView& map, std::int64_t ns) {
    MarkerArray a;
    for (std::size_t i = 0; i < map.wires.size(); ++i) {
        Marker m;
        m.header = {ns, kMapFrame};
        m.ns = "wires";
        m.id = static_cast<std::int32_t>(i);
        m.type = Marker::kLineStrip;
        m.scale = {0.2, 0.2, 0.2};  // the line's width [m]: visible from a span away
        m.color = {1.0f, 0.55f, 0.0f, 1.0f};
        for (const Eigen::Vector3d& p : map.wires[i]) m.points.push_back({p.x(), p.y(), p.z()});
        a.markers.push_back(std::move(m));
    }
    return a;
}
MarkerArray TowerMarkers(const McapMapView& map, std::int64_t ns) {
    MarkerArray a;
    for (std::size_t i = 0; i < map.towers.size(); ++i) {
        const McapMapView::Box& b = map.towers[i];
        Marker m;
        m.header = {ns, kMapFrame};
        m.ns = "towers";
        m.id = static_cast<std::int32_t>(i);
        m.type = Marker::kCube;
        const Eigen::Vector3d c = 0.5 * (b.min + b.max), size = b.max - b.min;
        m.pose.position = {c.x(), c.y(), c.z()};
        m.scale = {size.x(), size.y(), size.z()};
        m.color = {0.6f, 0.6f, 0.65f, 0.4f};
        a.markers.push_back(std::move(m));
    }
    return a;
}

// Stamps: epoch + flight time, exact in integer nanoseconds, within builtin_interfaces/Time.
std::int64_t Stamp(double t, std::int64_t epoch_ns, const std::string& where) {
    const std::int64_t ns = epoch_ns + TimeNs(t, where);
    if (ns < 0 || ns >= (std::int64_t(1) << 31) * kNsPerS) {
        throw io::DataError(where, 0,
                            "time " + std::to_string(t) + " s after the epoch " +
                                FormatEpoch(epoch_ns) +
                                " s is outside a ROS 2 stamp's range ([0, 2^31) s)");
    }
    return ns;
}

// A trajectory as one Path stamped `ns`, each pose at epoch + its own flight time.
Path ToPath(const std::vector<io::StampedPose>& poses, std::int64_t ns, std::int64_t epoch_ns,
            const std::string& where) {
    Path path;
    path.header = {ns, kMapFrame};
    for (const io::StampedPose& p : poses) {
        path.poses.push_back({{Stamp(p.t, epoch_ns, where), kMapFrame}, ToPose(p.T)});
    }
    return path;
}
// The ground truth's: the numbers groundtruth.tum holds.
Path TruthPath(const std::vector<std::array<double, 8>>& rows,
               const std::vector<io::StampedPose>& gt, std::int64_t ns, std::int64_t epoch_ns,
               const std::string& where) {
    Path path = ToPath(gt, ns, epoch_ns, where);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        path.poses[k].pose.position = {rows[k][1], rows[k][2], rows[k][3]};
        path.poses[k].pose.orientation = {rows[k][4], rows[k][5], rows[k][6], rows[k][7]};
    }
    return path;
}

void WriteAll(mcap_io::McapWriter& w, const FlightReader& flight, const McapExportOptions& opt) {
    const FlightRecord& rec = flight.record();
    const std::string gt_path = (fs::path(flight.dir()) / "groundtruth.tum").string();
    const std::vector<std::array<double, 8>> rows = recording_text::RawTumRows(gt_path);
    if (rows.size() != rec.groundtruth.size()) {
        throw io::DataError(gt_path, 0, "pose count changed while exporting");
    }
    const std::string imu_path = (fs::path(flight.dir()) / "imu.csv").string();
    const std::string meta_path = (fs::path(flight.dir()) / "meta.yaml").string();
    String meta{io::ReadFileBytes(meta_path, 1 << 24)};
    config::Reader meta_yaml = config::Reader::FromString(meta.data, meta_path);
    if (meta_yaml.Has(kEpochKey)) {
        meta_yaml.Fail(kEpochKey, "a flight's meta.yaml has no bag epoch (an export adds it)");
    }
    config::Reader imu_yaml = meta_yaml.Child("imu");
    const ImuConfig imu_config = LoadImuConfig(imu_yaml);
    if (!meta.data.empty() && meta.data.back() != '\n') meta.data += '\n';
    meta.data += std::string(kEpochKey) + ": " + FormatEpoch(opt.epoch_ns) + "\n";

    auto schema = [&w](auto type) {
        using M = decltype(type);
        return w.AddSchema(SchemaName<M>(), "ros2msg", SchemaText<M>());
    };
    const std::map<std::string, std::string> latched = Qos(true), stream = Qos(false);
    auto channel = [&w](std::uint16_t schema_id, const std::string& topic, const auto& qos) {
        return w.AddChannel(schema_id, topic, "cdr", qos);
    };
    const std::uint16_t tf_schema = schema(TFMessage{});
    const std::uint16_t meta_ch = channel(schema(String{}), "/spanbench/meta", latched);
    const std::uint16_t static_ch = channel(tf_schema, "/tf_static", latched);
    const std::uint16_t tf_ch = opt.tf ? channel(tf_schema, "/tf", stream) : 0;
    const std::uint16_t imu_ch = channel(schema(Imu{}), "/imu", stream);
    const std::uint16_t gt_ch = channel(schema(Odometry{}), "/ground_truth", stream);
    const std::uint16_t cloud_ch = channel(schema(PointCloud2{}), "/velodyne_points", stream);
    const std::uint16_t path_schema = schema(Path{});
    const std::uint16_t gt_path_ch = channel(path_schema, "/ground_truth/path", latched);
    std::uint16_t wires_ch = 0, towers_ch = 0;
    if (opt.map) {
        const std::uint16_t markers = schema(MarkerArray{});
        wires_ch = channel(markers, "/map/wires", latched);
        towers_ch = channel(markers, "/map/towers", latched);
    }
    std::vector<std::uint16_t> estimate_ch;
    for (const McapTrajectory& e : opt.estimates) {
        estimate_ch.push_back(channel(path_schema, "/estimate/" + e.name, latched));
    }
    auto put = [&w](std::uint16_t ch, std::int64_t ns, const std::string& data) {
        w.AddMessage(ch, static_cast<std::uint64_t>(ns), data);
    };

    const std::int64_t t0 =
        Stamp(std::min(rec.groundtruth.front().t, rec.imu.front().t), opt.epoch_ns, gt_path);
    put(meta_ch, t0, Encode(meta));
    TFMessage statics;
    statics.transforms.push_back(Stamped(t0, kBodyFrame, kLidarFrame, rec.T_body_lidar));
    statics.transforms.push_back(Stamped(t0, kBodyFrame, kImuFrame, rec.T_body_imu));
    put(static_ch, t0, Encode(statics));

    const Eigen::Isometry3d T_lidar_body = rec.T_body_lidar.inverse();
    std::size_t i = 0;  // next IMU sample
    auto imu_until = [&](double t_end) {
        for (; i < rec.imu.size() && rec.imu[i].t < t_end; ++i) {
            const std::int64_t s = Stamp(rec.imu[i].t, opt.epoch_ns, imu_path);
            put(imu_ch, s, Encode(ToImu(rec.imu[i], imu_config, s)));
        }
    };
    for (int k = 0; k < rec.frames; ++k) {
        const double t = rec.groundtruth[k].t;
        imu_until(t);
        const std::int64_t s = Stamp(t, opt.epoch_ns, gt_path);
        put(gt_ch, s, Encode(ToOdometry(rows, rec.groundtruth, k, s)));
        if (k == 0) {  // the viewing messages, once, whole
            put(gt_path_ch, s, Encode(TruthPath(rows, rec.groundtruth, s, opt.epoch_ns, gt_path)));
            if (opt.map) {
                put(wires_ch, s, Encode(WireMarkers(*opt.map, s)));
                put(towers_ch, s, Encode(TowerMarkers(*opt.map, s)));
            }
            for (std::size_t e = 0; e < opt.estimates.size(); ++e) {
                const McapTrajectory& est = opt.estimates[e];
                put(estimate_ch[e], s, Encode(ToPath(est.poses, s, opt.epoch_ns, est.file)));
            }
        }
        if (opt.tf) {
            TFMessage tf;
            tf.transforms.push_back(
                Stamped(s, kMapFrame, kBodyFrame, rec.groundtruth[k].T * T_lidar_body));
            put(tf_ch, s, Encode(tf));
        }
        put(cloud_ch, s, Encode(ToCloud(flight.Frame(k), s)));
    }
    imu_until(1e300);
}

}  // namespace

bool IsMcapFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[mcap_io::kMagicSize];
    return in.read(head, sizeof(head)) && std::memcmp(head, mcap_io::kMagic, sizeof(head)) == 0;
}

void ExportMcap(const FlightReader& flight, const std::string& path,
                const McapExportOptions& options) {
    if (!mcap_io::KnownCompression(options.compression)) {
        throw io::WriteError("cannot write " + path + ": no chunk compression '" +
                             options.compression + "' (zstd, lz4 or none)");
    }
    io::WriteAtomically(
        path,
        [&](std::ostream& out) {
            mcap_io::McapWriter w(out, options.compression, options.chunk_bytes);
            WriteAll(w, flight, options);
            w.Close();
        },
        /*binary=*/true);
}

}  // namespace spanbench::sim
