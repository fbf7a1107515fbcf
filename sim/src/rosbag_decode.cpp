// Bounded decoding of serialized ROS messages (see rosbag_decode.hpp): a walk over the bytes
// that checks every length before ROS's own deserializer allocates anything. Also the bag
// epoch's text (rosbag.hpp), which the CLI and the meta text share.
#include "rosbag_decode.hpp"

#include <ros/serialization.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "recording_text.hpp"
#include "rosbag_names.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {

std::optional<std::int64_t> ParseBagEpoch(const std::string& seconds) {
    const std::size_t dot = seconds.find('.');
    const std::string whole = seconds.substr(0, dot);
    const std::string frac = dot == std::string::npos ? "" : seconds.substr(dot + 1);
    auto digits = [](const std::string& s) {
        return s.find_first_not_of("0123456789") == std::string::npos;
    };
    if (whole.empty() || whole.size() > 10 || !digits(whole) || frac.size() > 9 || !digits(frac) ||
        (dot != std::string::npos && frac.empty())) {
        return std::nullopt;
    }
    const std::int64_t s = std::stoll(whole);
    if (s >= (std::int64_t(1) << 32)) return std::nullopt;
    return s * rosbag_io::kNsPerS +
           (frac.empty() ? 0 : std::stoll(frac + std::string(9 - frac.size(), '0')));
}

std::string FormatBagEpoch(std::int64_t epoch_ns) { return recording_text::FormatEpoch(epoch_ns); }

}  // namespace spanbench::sim

namespace spanbench::sim::rosbag_io {
namespace {

// A cursor over a serialized message that refuses to read past its end or to take a length
// that the bytes left cannot hold.
class Walker {
  public:
    Walker(const std::uint8_t* data, std::size_t size, const std::string& where, const char* type)
        : data_(data), size_(size), where_(where), type_(type) {}

    void Skip(std::size_t n) {
        if (n > size_ - pos_) Fail("truncated: " + std::to_string(n) + " bytes wanted");
        pos_ += n;
    }
    /// A 32-bit element count, checked against the bytes left (`min_bytes` per element).
    std::uint32_t Count(std::size_t min_bytes) {
        const std::size_t at = pos_;
        Skip(4);
        std::uint32_t n;
        std::memcpy(&n, data_ + at, 4);
        if (min_bytes > 0 && n > (size_ - pos_) / min_bytes) {
            pos_ = at;
            Fail("a length of " + std::to_string(n) + " where " + std::to_string(size_ - at - 4) +
                 " bytes are left");
        }
        return n;
    }
    void String() { Skip(Count(1)); }
    void Header() {
        Skip(12);  // seq, stamp
        String();  // frame_id
    }
    void Doubles(std::size_t n) { Skip(8 * n); }
    void End() const {
        if (pos_ != size_) Fail(std::to_string(size_ - pos_) + " bytes after the message");
    }
    [[noreturn]] void Fail(const std::string& why) const {
        throw io::DataError(where_, 0,
                            std::string("not a ") + type_ + " (" + why + " at byte " +
                                std::to_string(pos_) + " of " + std::to_string(size_) + ")");
    }

  private:
    const std::uint8_t* data_;
    std::size_t size_, pos_ = 0;
    const std::string& where_;
    const char* type_;
};

// The walks, in the field order of each message definition.
void WalkCloud(Walker& w) {
    w.Header();
    w.Skip(8);                                                // height, width
    for (std::uint32_t n = w.Count(13), i = 0; i < n; ++i) {  // PointField: name, 4 + 1 + 4
        w.String();
        w.Skip(9);
    }
    w.Skip(9);           // is_bigendian, point_step, row_step
    w.Skip(w.Count(1));  // data
    w.Skip(1);           // is_dense
}
void WalkImu(Walker& w) {
    w.Header();
    w.Doubles(4 + 9 + 3 + 9 + 3 + 9);  // orientation, angular velocity, acceleration + covariances
}
void WalkOdometry(Walker& w) {
    w.Header();
    w.String();                  // child_frame_id
    w.Doubles(7 + 36 + 6 + 36);  // pose, its covariance, twist, its covariance
}
void WalkPoseStamped(Walker& w) {
    w.Header();
    w.Doubles(7);
}
void WalkTf(Walker& w) {
    for (std::uint32_t n = w.Count(12 + 4 + 4 + 56), i = 0; i < n; ++i) {
        w.Header();
        w.String();  // child_frame_id
        w.Doubles(7);
    }
}
void WalkString(Walker& w) { w.String(); }

template <class M>
void Deserialize(const std::uint8_t* data, std::size_t size, const std::string& where,
                 void (*walk)(Walker&), M* out) {
    Walker w(data, size, where, ros::message_traits::DataType<M>::value());
    walk(w);
    w.End();
    try {
        ros::serialization::IStream in(const_cast<std::uint8_t*>(data),
                                       static_cast<std::uint32_t>(size));
        ros::serialization::deserialize(in, *out);
    } catch (const ros::Exception& e) {  // the walk above leaves nothing for this to find
        w.Fail(e.what());
    }
}

}  // namespace

void Decode(const std::uint8_t* d, std::size_t n, const std::string& where,
            sensor_msgs::PointCloud2* out) {
    Deserialize(d, n, where, WalkCloud, out);
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, sensor_msgs::Imu* out) {
    Deserialize(d, n, where, WalkImu, out);
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where,
            nav_msgs::Odometry* out) {
    Deserialize(d, n, where, WalkOdometry, out);
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where,
            geometry_msgs::PoseStamped* out) {
    Deserialize(d, n, where, WalkPoseStamped, out);
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where,
            tf2_msgs::TFMessage* out) {
    Deserialize(d, n, where, WalkTf, out);
}
void Decode(const std::uint8_t* d, std::size_t n, const std::string& where, std_msgs::String* out) {
    Deserialize(d, n, where, WalkString, out);
}

ImuRecord ImuSample(const sensor_msgs::Imu& imu, const std::string& where, std::int64_t epoch_ns) {
    ImuRecord r;
    r.t = FromRosTime(imu.header.stamp, epoch_ns);
    const auto& w = imu.angular_velocity;
    const auto& a = imu.linear_acceleration;
    r.gyro = Eigen::Vector3d(w.x, w.y, w.z);
    r.accel = Eigen::Vector3d(a.x, a.y, a.z);
    if (!r.gyro.allFinite() || !r.accel.allFinite()) {
        throw io::DataError(where, 0, "angular_velocity or linear_acceleration is not finite");
    }
    return r;
}

io::StampedPose PoseSample(double t, const geometry_msgs::Pose& p, const std::string& where) {
    char line[512];
    std::snprintf(line, sizeof(line), "%.9f %.9f %.9f %.9f %.12f %.12f %.12f %.12f", t,
                  p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                  p.orientation.z, p.orientation.w);
    std::string why;
    const std::optional<io::StampedPose> pose = io::ParseTumLine(line, &why);
    if (!pose) throw io::DataError(where, 0, "pose: " + why);
    return *pose;
}

FlightRecord MetaSetup(const std::string& text, const std::string& where, std::int64_t* epoch_ns) {
    FlightRecord setup;
    try {
        config::Reader meta = config::Reader::FromString(text, where);
        ReadFlightSetup(meta.node(), where, setup);
        std::string epoch;
        *epoch_ns = 0;  // an export that recorded none: stamps were the flight's times
        if (meta.Optional(kEpochKey, &epoch)) {
            const std::optional<std::int64_t> ns = ParseBagEpoch(epoch);
            if (!ns) meta.Fail(kEpochKey, "'" + epoch + "' is no epoch (decimal s in [0, 2^32))");
            *epoch_ns = *ns;
        }
    } catch (const YAML::Exception& e) {
        throw io::DataError(where, 0, e.what());
    }
    return setup;
}

void CheckPointTimes(const std::vector<ScanPoint>& points, double scan_period_s,
                     const std::string& file, const std::string& scan) {
    const double limit = 1.5 * scan_period_s;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double t = points[i].time;
        if (std::isfinite(t) && std::abs(t) <= limit) continue;
        char what[160];
        std::snprintf(what, sizeof(what),
                      "point %zu: time %g s is %s (|time| <= 1.5 scan periods, %g s)", i, t,
                      std::isfinite(t) ? "outside its scan" : "not a finite number", limit);
        throw io::DataError(file, 0, scan + " " + what);
    }
}

}  // namespace spanbench::sim::rosbag_io
