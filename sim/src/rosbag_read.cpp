// BagReader: a ROS 1 bag as a FrameSource. Everything but the scans is read at construction
// (every cloud is checked then too); scans are converted one by one in Next(). rosbag reads the
// records; their messages are decoded by spanbench's own bounded decoder (rosbag_decode.hpp).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "rosbag_cloud.hpp"
#include "rosbag_decode.hpp"
#include "rosbag_names.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {

using namespace rosbag_io;

namespace {

// A record's message decoded from its raw bytes by rosbag_io::Decode (not rosbag's instantiate,
// whose deserializer allocates whatever a corrupt length says); nullopt when the record holds
// another type.
template <class M>
std::optional<M> Instantiate(const rosbag::MessageInstance& m, const std::string& where) {
    if (!m.isType<M>()) return std::nullopt;
    const std::uint32_t size = m.size();
    constexpr std::uint32_t kMaxBytes = 1u << 30;  // a 128-beam scan is ~10 MB
    if (size > kMaxBytes) {
        throw io::DataError(where, 0,
                            "a message of " + std::to_string(size) +
                                " bytes (more than the 1 GiB a message may take)");
    }
    std::vector<std::uint8_t> bytes(size);
    ros::serialization::OStream out(bytes.data(), size);
    m.write(out);
    M msg;
    Decode(bytes.data(), bytes.size(), where, &msg);
    return msg;
}

Eigen::Isometry3d IsometryOf(const geometry_msgs::Transform& tf) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(tf.translation.x, tf.translation.y, tf.translation.z);
    T.linear() = Eigen::Quaterniond(tf.rotation.w, tf.rotation.x, tf.rotation.y, tf.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    return T;
}

// /tf_static as a forest: each child's parent and T_parent_child.
class StaticTree {
  public:
    void Add(const geometry_msgs::TransformStamped& t) {
        edges_[t.child_frame_id] = {t.header.frame_id, IsometryOf(t.transform)};
    }
    /// T_a_b when a and b hang in one tree.
    std::optional<Eigen::Isometry3d> Lookup(const std::string& a, const std::string& b) const {
        const auto [root_a, T_ra] = ToRoot(a);
        const auto [root_b, T_rb] = ToRoot(b);
        if (root_a != root_b) return std::nullopt;
        return T_ra.inverse() * T_rb;
    }

  private:
    std::pair<std::string, Eigen::Isometry3d> ToRoot(std::string frame) const {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        for (int depth = 0; depth < 64; ++depth) {  // a cycle stops here
            const auto it = edges_.find(frame);
            if (it == edges_.end()) break;
            T = it->second.second * T;
            frame = it->second.first;
        }
        return {frame, T};
    }
    std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> edges_;
};

}  // namespace

struct BagReader::Impl {
    std::string path;
    BagTopics topics;
    rosbag::Bag bag;
    FlightRecord record;
    std::vector<rosbag::MessageInstance> scans;  // header-stamp order
    std::vector<CloudLayout> layouts;
    std::string lidar_frame;
    std::int64_t epoch_ns = 0;  // what the stamps count from (a spanbench export's meta)
    int next = 0;

    std::string Where(const std::string& topic, std::size_t message) const {
        return path + ": topic '" + topic + "' message " + std::to_string(message);
    }
    [[noreturn]] void Fail(const std::string& what) const { throw io::DataError(path, 0, what); }

    void Open();
    std::map<std::string, std::string> Topics() const;
    void RequireTopic(const std::map<std::string, std::string>& types, const std::string& topic,
                      std::initializer_list<const char*> wanted) const;
    void ReadScans();
    void ReadImu();
    std::vector<io::StampedPose> ReadGroundTruth(const StaticTree& tree);
    StaticTree ReadStatic();
    bool ReadMeta();
    void ReadForeignSetup(const StaticTree& tree);
};

void BagReader::Impl::Open() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) Fail("no such bag file");
    bag.open(path, rosbag::bagmode::Read);
}

std::map<std::string, std::string> BagReader::Impl::Topics() const {
    std::map<std::string, std::string> types;
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
    return types;
}

void BagReader::Impl::RequireTopic(const std::map<std::string, std::string>& types,
                                   const std::string& topic,
                                   std::initializer_list<const char*> wanted) const {
    std::string want;
    for (const char* w : wanted) want += (want.empty() ? "" : " or ") + std::string(w);
    const auto it = types.find(topic);
    if (it == types.end()) {
        std::string list;
        for (const auto& [name, type] : types) list += (list.empty() ? "" : ", ") + name;
        Fail("no topic '" + topic + "' (" + want +
             "); the bag has: " + (list.empty() ? "no topics" : list));
    }
    for (const char* w : wanted) {
        if (it->second == w) return;
    }
    Fail("topic '" + topic + "' is " + it->second + ", expected " + want);
}

void BagReader::Impl::ReadScans() {
    rosbag::View view(bag, rosbag::TopicQuery(topics.lidar));
    std::vector<std::pair<double, std::size_t>> order;
    std::vector<rosbag::MessageInstance> found;
    for (const rosbag::MessageInstance& m : view) {
        const auto cloud =
            Instantiate<sensor_msgs::PointCloud2>(m, Where(topics.lidar, found.size()));
        if (!cloud) Fail("topic '" + topics.lidar + "' holds a message that is no PointCloud2");
        layouts.push_back(ResolveLayout(*cloud, Where(topics.lidar, found.size())));
        if (found.empty()) lidar_frame = cloud->header.frame_id;
        order.emplace_back(FromRosTime(cloud->header.stamp, epoch_ns), found.size());
        found.push_back(m);
    }
    if (found.empty()) Fail("topic '" + topics.lidar + "' has no messages");
    std::stable_sort(order.begin(), order.end());
    std::vector<CloudLayout> sorted_layouts;
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && !(order[k].first > order[k - 1].first)) {
            Fail("topic '" + topics.lidar + "': two scans stamped " +
                 std::to_string(order[k].first) + " s");
        }
        scans.push_back(found[order[k].second]);
        sorted_layouts.push_back(layouts[order[k].second]);
    }
    layouts = std::move(sorted_layouts);
    record.frames = static_cast<int>(scans.size());
    for (const auto& o : order)
        record.groundtruth.push_back({o.first, Eigen::Isometry3d::Identity()});  // poses later
}

void BagReader::Impl::ReadImu() {
    rosbag::View view(bag, rosbag::TopicQuery(topics.imu));
    std::size_t n = 0;
    for (const rosbag::MessageInstance& m : view) {
        const auto imu = Instantiate<sensor_msgs::Imu>(m, Where(topics.imu, n));
        if (!imu) Fail("topic '" + topics.imu + "' holds a message that is no sensor_msgs/Imu");
        record.imu.push_back(ImuSample(*imu, Where(topics.imu, n), epoch_ns));
        ++n;
    }
    if (record.imu.empty()) Fail("topic '" + topics.imu + "' has no messages");
    auto by_time = [](const ImuRecord& a, const ImuRecord& b) { return a.t < b.t; };
    std::stable_sort(record.imu.begin(), record.imu.end(), by_time);
    // Samples stamped alike (a driver's repeated stamp): the first is kept.
    record.imu.erase(std::unique(record.imu.begin(), record.imu.end(),
                                 [](const ImuRecord& a, const ImuRecord& b) { return a.t == b.t; }),
                     record.imu.end());
}

StaticTree BagReader::Impl::ReadStatic() {
    StaticTree tree;
    rosbag::View view(bag, rosbag::TopicQuery(kTfStaticTopic));
    std::size_t n = 0;
    for (const rosbag::MessageInstance& m : view) {
        if (const auto tf = Instantiate<tf2_msgs::TFMessage>(m, Where(kTfStaticTopic, n++))) {
            for (const auto& t : tf->transforms) tree.Add(t);
        }
    }
    return tree;
}

std::vector<io::StampedPose> BagReader::Impl::ReadGroundTruth(const StaticTree& tree) {
    rosbag::View view(bag, rosbag::TopicQuery(topics.ground_truth));
    std::vector<io::StampedPose> poses;
    std::string child;
    for (const rosbag::MessageInstance& m : view) {
        const std::string where = Where(topics.ground_truth, poses.size());
        if (const auto odom = Instantiate<nav_msgs::Odometry>(m, where)) {
            child = odom->child_frame_id;
            poses.push_back(
                PoseSample(FromRosTime(odom->header.stamp, epoch_ns), odom->pose.pose, where));
        } else if (const auto ps = Instantiate<geometry_msgs::PoseStamped>(m, where)) {
            poses.push_back(PoseSample(FromRosTime(ps->header.stamp, epoch_ns), ps->pose, where));
        } else {
            throw io::DataError(where, 0, "pose: not a nav_msgs/Odometry or PoseStamped");
        }
    }
    if (poses.empty()) Fail("topic '" + topics.ground_truth + "' has no messages");
    std::stable_sort(poses.begin(), poses.end(),
                     [](const io::StampedPose& a, const io::StampedPose& b) { return a.t < b.t; });
    if (!child.empty() && child != lidar_frame) {  // the pose of another frame: move to the lidar
        const auto T_child_lidar = tree.Lookup(child, lidar_frame);
        if (!T_child_lidar) {
            Fail(std::string(kTfStaticTopic) + ": no transform from '" + child + "' (" +
                 topics.ground_truth + "'s child frame) to '" + lidar_frame +
                 "' (the lidar topic's frame)");
        }
        for (io::StampedPose& p : poses) p.T = p.T * *T_child_lidar;
    }
    return poses;
}

// A spanbench export: the set-up and the epoch its stamps count from.
bool BagReader::Impl::ReadMeta() {
    rosbag::View view(bag, rosbag::TopicQuery(kMetaTopic));
    for (const rosbag::MessageInstance& m : view) {
        const std::string where = path + ":" + kMetaTopic;
        const auto text = Instantiate<std_msgs::String>(m, where);
        if (!text) continue;
        const FlightRecord setup = MetaSetup(text->data, where, &epoch_ns);
        record.scan_period_s = setup.scan_period_s;
        record.T_body_lidar = setup.T_body_lidar;
        record.T_body_imu = setup.T_body_imu;
        record.world_dir = setup.world_dir;
        return true;
    }
    return false;
}

// Anyone's bag: the body is the lidar, the IMU where /tf_static puts it.
void BagReader::Impl::ReadForeignSetup(const StaticTree& tree) {
    std::string imu_frame;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.imu))) {
        if (const auto imu = Instantiate<sensor_msgs::Imu>(m, Where(topics.imu, 0))) {
            imu_frame = imu->header.frame_id;
        }
        break;
    }
    if (imu_frame != lidar_frame && !imu_frame.empty()) {
        const auto T_lidar_imu = tree.Lookup(lidar_frame, imu_frame);
        if (!T_lidar_imu) {
            Fail(std::string(kTfStaticTopic) + ": no transform between '" + lidar_frame +
                 "' (the lidar topic's frame) and '" + imu_frame + "' (the IMU topic's frame)");
        }
        record.T_body_imu = *T_lidar_imu;
    }
    std::vector<double> steps;
    for (std::size_t k = 1; k < record.groundtruth.size(); ++k) {
        steps.push_back(record.groundtruth[k].t - record.groundtruth[k - 1].t);
    }
    if (!steps.empty()) {
        std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
        record.scan_period_s = steps[steps.size() / 2];
    }
}

BagReader::BagReader(const std::string& bag_path, const BagTopics& topics)
    : impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    d.path = bag_path;
    d.topics = topics;
    try {
        d.Open();
        const std::map<std::string, std::string> types = d.Topics();
        d.RequireTopic(types, topics.lidar, {"sensor_msgs/PointCloud2"});
        d.RequireTopic(types, topics.imu, {"sensor_msgs/Imu"});
        d.RequireTopic(types, topics.ground_truth,
                       {"nav_msgs/Odometry", "geometry_msgs/PoseStamped"});
        const bool spanbench_export = d.ReadMeta();
        d.ReadScans();
        d.ReadImu();
        const StaticTree tree = d.ReadStatic();
        if (!spanbench_export) d.ReadForeignSetup(tree);
        d.record.trajectory = d.ReadGroundTruth(tree);
    } catch (const rosbag::BagException& e) {
        d.Fail(std::string("not a readable ROS 1 bag, truncated or corrupt (") + e.what() + ")");
    } catch (const ros::Exception& e) {  // a message that does not deserialize
        d.Fail(std::string("a message does not deserialize (") + e.what() + ")");
    }
    // Ground truth at each scan start: the pose stamped there, else interpolated.
    const std::vector<io::StampedPose>& gt = d.record.trajectory;
    for (io::StampedPose& s : d.record.groundtruth) {
        const auto it = std::lower_bound(
            gt.begin(), gt.end(), s.t, [](const io::StampedPose& p, double t) { return p.t < t; });
        s.T = it != gt.end() && it->t == s.t ? it->T : io::InterpolatePose(gt, s.t);
    }
}

BagReader::~BagReader() = default;

const FlightRecord& BagReader::record() const { return impl_->record; }

int BagReader::next_index() const { return impl_->next; }

RecordedFrame BagReader::Next() {
    Impl& d = *impl_;
    if (d.next >= d.record.frames) {
        throw std::out_of_range("frame " + std::to_string(d.next) + " of " +
                                std::to_string(d.record.frames));
    }
    RecordedFrame f;
    f.index = d.next;
    f.t_start = d.record.groundtruth[d.next].t;
    try {
        const std::string scan = "topic '" + d.topics.lidar + "': scan " + std::to_string(d.next);
        const auto cloud =
            Instantiate<sensor_msgs::PointCloud2>(d.scans[d.next], d.path + ": " + scan);
        if (!cloud) d.Fail(scan + " is no PointCloud2");
        // Absolute point times count from the stamp itself, not from the epoch.
        f.points = rosbag_io::ToScanPoints(*cloud, d.layouts[d.next],
                                           FromRosTime(cloud->header.stamp), d.path + ": " + scan);
        CheckPointTimes(f.points, d.record.scan_period_s, d.path, scan);
    } catch (const rosbag::BagException& e) {
        d.Fail(std::string("not a readable ROS 1 bag, truncated or corrupt (") + e.what() + ")");
    } catch (const ros::Exception& e) {
        d.Fail(std::string("a message does not deserialize (") + e.what() + ")");
    }
    ++d.next;
    return f;
}

}  // namespace spanbench::sim
