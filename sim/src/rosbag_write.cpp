// ExportRosbag: a recorded flight as a ROS 1 bag, messages interleaved in stamp order.
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/PointField.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "recording_text.hpp"
#include "rosbag_names.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {
namespace {

using namespace rosbag_io;

geometry_msgs::Transform ToTransform(const Eigen::Isometry3d& T) {
    const Eigen::Quaterniond q(T.rotation());
    geometry_msgs::Transform out;
    out.translation.x = T.translation().x();
    out.translation.y = T.translation().y();
    out.translation.z = T.translation().z();
    out.rotation.x = q.x();
    out.rotation.y = q.y();
    out.rotation.z = q.z();
    out.rotation.w = q.w();
    return out;
}

geometry_msgs::TransformStamped Stamped(const ros::Time& t, const char* parent, const char* child,
                                        const Eigen::Isometry3d& T) {
    geometry_msgs::TransformStamped out;
    out.header.stamp = t;
    out.header.frame_id = parent;
    out.child_frame_id = child;
    out.transform = ToTransform(T);
    return out;
}

// The Velodyne driver's PointcloudXYZIRT layout: x y z intensity (float32), ring (uint16),
// time (float32, s after the scan start), packed: 22 bytes a point.
sensor_msgs::PointCloud2 ToCloud(const RecordedFrame& f, const ros::Time& stamp) {
    sensor_msgs::PointCloud2 c;
    c.header.stamp = stamp;
    c.header.seq = static_cast<std::uint32_t>(f.index);
    c.header.frame_id = kLidarFrame;
    const std::pair<const char*, std::uint8_t> fields[] = {
        {"x", sensor_msgs::PointField::FLOAT32},   {"y", sensor_msgs::PointField::FLOAT32},
        {"z", sensor_msgs::PointField::FLOAT32},   {"intensity", sensor_msgs::PointField::FLOAT32},
        {"ring", sensor_msgs::PointField::UINT16}, {"time", sensor_msgs::PointField::FLOAT32}};
    std::uint32_t offset = 0;
    for (const auto& [name, type] : fields) {
        sensor_msgs::PointField pf;
        pf.name = name;
        pf.offset = offset;
        pf.datatype = type;
        pf.count = 1;
        c.fields.push_back(pf);
        offset += type == sensor_msgs::PointField::UINT16 ? 2 : 4;
    }
    c.point_step = offset;
    c.height = 1;
    c.width = static_cast<std::uint32_t>(f.points.size());
    c.row_step = c.point_step * c.width;
    c.is_bigendian = false;
    c.is_dense = true;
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

// Ground truth at scan k: the pose as groundtruth.tum holds it, twist (child frame) by forward
// differences to the next scan (backward at the last).
nav_msgs::Odometry ToOdometry(const std::vector<std::array<double, 8>>& rows,
                              const std::vector<io::StampedPose>& gt, std::size_t k,
                              const ros::Time& stamp) {
    nav_msgs::Odometry o;
    o.header.stamp = stamp;
    o.header.frame_id = kMapFrame;
    o.child_frame_id = kLidarFrame;
    const std::array<double, 8>& r = rows[k];
    o.pose.pose.position.x = r[1];
    o.pose.pose.position.y = r[2];
    o.pose.pose.position.z = r[3];
    o.pose.pose.orientation.x = r[4];
    o.pose.pose.orientation.y = r[5];
    o.pose.pose.orientation.z = r[6];
    o.pose.pose.orientation.w = r[7];
    if (gt.size() > 1) {
        const std::size_t a = k + 1 < gt.size() ? k : k - 1, b = a + 1;
        const double dt = gt[b].t - gt[a].t;
        const Eigen::Matrix3d R = gt[k].T.rotation();
        const Eigen::Vector3d v =
            R.transpose() * (gt[b].T.translation() - gt[a].T.translation()) / dt;
        const Eigen::AngleAxisd w(gt[a].T.rotation().transpose() * gt[b].T.rotation());
        const Eigen::Vector3d omega = w.axis() * w.angle() / dt;
        o.twist.twist.linear.x = v.x();
        o.twist.twist.linear.y = v.y();
        o.twist.twist.linear.z = v.z();
        o.twist.twist.angular.x = omega.x();
        o.twist.twist.angular.y = omega.y();
        o.twist.twist.angular.z = omega.z();
    }
    return o;
}

// The per-sample variance of the IMU's white noise, as the simulator draws it: σ = v·N·√rate
// (N the noise density, v the vibration multiplier), so σ² = (v·N)²·rate; per axis, the axes
// independent. The bias random walk and a device's errors (conditions) are not white: not in it.
struct ImuVariance {
    double gyro = 0.0;   ///< [(rad/s)²]
    double accel = 0.0;  ///< [(m/s²)²]
};

ImuVariance WhiteNoiseVariance(const ImuConfig& c) {
    const double g = c.vibration_multiplier * c.gyroscope_noise_density;
    const double a = c.vibration_multiplier * c.accelerometer_noise_density;
    return {g * g * c.rate_hz, a * a * c.rate_hz};
}

sensor_msgs::Imu ToImu(const ImuRecord& r, const ImuVariance& var, const ros::Time& stamp,
                       std::uint32_t seq) {
    sensor_msgs::Imu m;
    m.header.stamp = stamp;
    m.header.seq = seq;
    m.header.frame_id = kImuFrame;
    m.orientation.w = 1.0;
    m.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
    for (int i = 0; i < 3; ++i) {
        m.angular_velocity_covariance[4 * i] = var.gyro;
        m.linear_acceleration_covariance[4 * i] = var.accel;
    }
    m.angular_velocity.x = r.gyro.x();
    m.angular_velocity.y = r.gyro.y();
    m.angular_velocity.z = r.gyro.z();
    m.linear_acceleration.x = r.accel.x();
    m.linear_acceleration.y = r.accel.y();
    m.linear_acceleration.z = r.accel.z();
    return m;
}

// The bag's receipt time: the stamp, but rosbag refuses times below ros::TIME_MIN (1 ns).
ros::Time BagTime(const ros::Time& t) { return t < ros::TIME_MIN ? ros::TIME_MIN : t; }

void WriteAll(rosbag::Bag& bag, const FlightReader& flight, const BagExportOptions& options) {
    namespace fs = std::filesystem;
    const FlightRecord& rec = flight.record();
    const std::string gt_path = (fs::path(flight.dir()) / "groundtruth.tum").string();
    const std::vector<std::array<double, 8>> rows = recording_text::RawTumRows(gt_path);
    if (rows.size() != rec.groundtruth.size()) {
        throw io::DataError(gt_path, 0, "pose count changed while exporting");
    }
    const std::string imu_path = (fs::path(flight.dir()) / "imu.csv").string();
    const std::int64_t epoch = options.epoch_ns;
    const ros::Time t0 =
        ToRosTime(std::min(rec.groundtruth.front().t, rec.imu.front().t), epoch, gt_path);

    // The meta text: meta.yaml, then the epoch the reader subtracts from every stamp.
    const std::string meta_path = (fs::path(flight.dir()) / "meta.yaml").string();
    std_msgs::String meta;
    meta.data = io::ReadFileBytes(meta_path, 1 << 24);
    config::Reader meta_yaml = config::Reader::FromString(meta.data, meta_path);
    if (meta_yaml.Has(kEpochKey)) {
        meta_yaml.Fail(kEpochKey, "a flight's meta.yaml has no bag epoch (an export adds it)");
    }
    config::Reader imu_yaml = meta_yaml.Child("imu");
    const ImuVariance var = WhiteNoiseVariance(LoadImuConfig(imu_yaml));
    if (!meta.data.empty() && meta.data.back() != '\n') meta.data += '\n';
    meta.data += std::string(kEpochKey) + ": " + FormatBagEpoch(epoch) + "\n";
    bag.write(kMetaTopic, BagTime(t0), meta);
    // Latched as tf2's static broadcaster publishes it (rosbag play re-latches it); a given
    // connection header replaces rosbag's own, so it carries the type fields too.
    using Traits = ros::message_traits::DataType<tf2_msgs::TFMessage>;
    auto latched = boost::make_shared<ros::M_string>();
    (*latched)["type"] = Traits::value();
    (*latched)["md5sum"] = ros::message_traits::MD5Sum<tf2_msgs::TFMessage>::value();
    (*latched)["message_definition"] =
        ros::message_traits::Definition<tf2_msgs::TFMessage>::value();
    (*latched)["latching"] = "1";
    (*latched)["callerid"] = "/spanbench";
    tf2_msgs::TFMessage statics;
    statics.transforms.push_back(Stamped(t0, kBodyFrame, kLidarFrame, rec.T_body_lidar));
    statics.transforms.push_back(Stamped(t0, kBodyFrame, kImuFrame, rec.T_body_imu));
    bag.write(kTfStaticTopic, BagTime(t0), statics, latched);

    const Eigen::Isometry3d T_lidar_body = rec.T_body_lidar.inverse();
    std::size_t i = 0;  // next IMU sample
    auto imu_until = [&](double t_end) {
        for (; i < rec.imu.size() && rec.imu[i].t < t_end; ++i) {
            const ros::Time s = ToRosTime(rec.imu[i].t, epoch, imu_path);
            bag.write("/imu", BagTime(s), ToImu(rec.imu[i], var, s, static_cast<std::uint32_t>(i)));
        }
    };
    for (int k = 0; k < rec.frames; ++k) {
        const double t = rec.groundtruth[k].t;
        imu_until(t);
        const ros::Time s = ToRosTime(t, epoch, gt_path);
        bag.write("/ground_truth", BagTime(s), ToOdometry(rows, rec.groundtruth, k, s));
        if (options.tf) {
            tf2_msgs::TFMessage tf;
            tf.transforms.push_back(
                Stamped(s, kMapFrame, kBodyFrame, rec.groundtruth[k].T * T_lidar_body));
            bag.write(kTfTopic, BagTime(s), tf);
        }
        bag.write("/velodyne_points", BagTime(s), ToCloud(flight.Frame(k), s));
    }
    imu_until(1e300);
}

}  // namespace

void ExportRosbag(const FlightReader& flight, const std::string& bag_path,
                  const BagExportOptions& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const std::string tmp = io::FileStage(bag_path);
    try {
        rosbag::Bag bag;
        bag.open(tmp, rosbag::bagmode::Write);
        WriteAll(bag, flight, options);
        bag.close();
    } catch (const rosbag::BagException& e) {
        fs::remove(tmp, ec);
        throw io::WriteError("cannot write " + bag_path + ": " + e.what());
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    io::CommitFileStage(tmp, bag_path);
}

}  // namespace spanbench::sim
