// McapReader: an MCAP recording as a FrameSource. Everything but the scans is read at
// construction (every cloud is checked then too); scans are decoded again one by one in Next().
#include <algorithm>
#include <map>
#include <optional>

#include "mcap_file.hpp"
#include "ros2_msgs.hpp"
#include "spanbench/sim/mcap.hpp"

namespace spanbench::sim {

using namespace ros2;

namespace {

constexpr const char* kMetaTopic = "/spanbench/meta";
constexpr const char* kTfStaticTopic = "/tf_static";

Eigen::Isometry3d IsometryOf(const TransformStamped& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(t.translation[0], t.translation[1], t.translation[2]);
    T.linear() = Eigen::Quaterniond(t.rotation[3], t.rotation[0], t.rotation[1], t.rotation[2])
                     .normalized()
                     .toRotationMatrix();
    return T;
}

// /tf_static as a forest: each child's parent and T_parent_child.
class StaticTree {
  public:
    void Add(const TransformStamped& t) {
        edges_[t.child_frame_id] = {t.header.frame_id, IsometryOf(t)};
    }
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

struct RawImu {
    std::int64_t ns;
    Imu msg;
};
struct RawPose {
    std::int64_t ns;
    Pose pose;
};

}  // namespace

struct McapReader::Impl {
    explicit Impl(const std::string& p) : file(p) {}
    mcap_io::McapFile file;
    BagTopics topics;
    FlightRecord record;
    std::vector<mcap_io::MessageRef> scans;  // header-stamp order
    std::vector<CloudLayout> layouts;
    std::vector<std::int64_t> scan_ns;
    std::string lidar_frame, imu_frame, gt_child;
    std::vector<RawImu> imu;
    std::vector<RawPose> poses;
    StaticTree tree;
    std::optional<std::string> meta;
    std::int64_t epoch_ns = 0;
    int next = 0;

    std::string Where(const std::string& topic, std::size_t n) const {
        return file.path() + ": topic '" + topic + "' message " + std::to_string(n);
    }
    [[noreturn]] void Fail(const std::string& what) const { file.Fail(what); }
    std::string SchemaOf(const std::string& topic) const;
    void RequireTopic(const std::string& topic, std::initializer_list<const char*> wanted) const;
    void Take(const mcap_io::Message& m, const mcap_io::MessageRef& ref);
    void Finish();
};

std::string McapReader::Impl::SchemaOf(const std::string& topic) const {
    for (const auto& [id, ch] : file.channels()) {
        if (ch.topic != topic) continue;
        const auto s = file.schemas().find(ch.schema_id);
        return s == file.schemas().end() ? "no schema" : s->second.name;
    }
    return "";
}

void McapReader::Impl::RequireTopic(const std::string& topic,
                                    std::initializer_list<const char*> wanted) const {
    std::string want;
    for (const char* w : wanted) want += (want.empty() ? "" : " or ") + std::string(w);
    const std::string schema = SchemaOf(topic);
    if (schema.empty()) {
        std::string list;
        for (const auto& [id, ch] : file.channels()) list += (list.empty() ? "" : ", ") + ch.topic;
        Fail("no topic '" + topic + "' (" + want +
             "); the file has: " + (list.empty() ? "no topics" : list));
    }
    for (const char* w : wanted) {
        if (schema == w) return;
    }
    Fail("topic '" + topic + "' is " + schema + ", expected " + want);
}

void McapReader::Impl::Take(const mcap_io::Message& m, const mcap_io::MessageRef& ref) {
    const mcap_io::ChannelInfo& ch = file.channels().at(m.channel);
    const auto s = file.schemas().find(ch.schema_id);
    if (s == file.schemas().end()) return;
    const std::string& type = s->second.name;
    const bool wanted = ch.topic == topics.lidar || ch.topic == topics.imu ||
                        ch.topic == topics.ground_truth || ch.topic == kTfStaticTopic ||
                        ch.topic == kMetaTopic;
    if (!wanted) return;
    if (ch.message_encoding != "cdr") {
        Fail("topic '" + ch.topic + "' is encoded '" + ch.message_encoding + "', expected cdr");
    }
    if (ch.topic == topics.lidar && type == SchemaName<PointCloud2>()) {
        const std::string where = Where(ch.topic, scans.size());
        PointCloud2 cloud;
        Decode(m.data, m.size, where, &cloud);
        layouts.push_back(ResolveLayout(cloud, where));
        if (scans.empty()) lidar_frame = cloud.header.frame_id;
        scan_ns.push_back(cloud.header.stamp_ns);
        scans.push_back(ref);
    } else if (ch.topic == topics.imu && type == SchemaName<Imu>()) {
        RawImu r;
        Decode(m.data, m.size, Where(ch.topic, imu.size()), &r.msg);
        if (imu.empty()) imu_frame = r.msg.header.frame_id;
        r.ns = r.msg.header.stamp_ns;
        imu.push_back(r);
    } else if (ch.topic == topics.ground_truth && type == SchemaName<Odometry>()) {
        Odometry o;
        Decode(m.data, m.size, Where(ch.topic, poses.size()), &o);
        gt_child = o.child_frame_id;
        poses.push_back({o.header.stamp_ns, o.pose});
    } else if (ch.topic == topics.ground_truth && type == SchemaName<PoseStamped>()) {
        PoseStamped p;
        Decode(m.data, m.size, Where(ch.topic, poses.size()), &p);
        poses.push_back({p.header.stamp_ns, p.pose});
    } else if (ch.topic == kTfStaticTopic && type == SchemaName<TFMessage>()) {
        TFMessage tf;
        Decode(m.data, m.size, Where(ch.topic, 0), &tf);
        for (const TransformStamped& t : tf.transforms) tree.Add(t);
    } else if (ch.topic == kMetaTopic && type == SchemaName<String>() && !meta) {
        String text;
        Decode(m.data, m.size, file.path() + ":" + kMetaTopic, &text);
        meta = text.data;
    }
}

void McapReader::Impl::Finish() {
    RequireTopic(topics.lidar, {SchemaName<PointCloud2>()});
    RequireTopic(topics.imu, {SchemaName<Imu>()});
    RequireTopic(topics.ground_truth, {SchemaName<Odometry>(), SchemaName<PoseStamped>()});
    if (scans.empty()) Fail("topic '" + topics.lidar + "' has no messages");
    if (imu.empty()) Fail("topic '" + topics.imu + "' has no messages");
    if (poses.empty()) Fail("topic '" + topics.ground_truth + "' has no messages");
    if (meta) {
        const FlightRecord setup = MetaSetup(*meta, file.path() + ":" + kMetaTopic, &epoch_ns);
        record.scan_period_s = setup.scan_period_s;
        record.T_body_lidar = setup.T_body_lidar;
        record.T_body_imu = setup.T_body_imu;
        record.world_dir = setup.world_dir;
        record.wire_gaps = setup.wire_gaps;
    }
    // Scans in stamp order.
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < scans.size(); ++k) {
        order.emplace_back(FlightTime(scan_ns[k], epoch_ns), k);
    }
    std::stable_sort(order.begin(), order.end());
    std::vector<mcap_io::MessageRef> sorted;
    std::vector<CloudLayout> sorted_layouts;
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && !(order[k].first > order[k - 1].first)) {
            Fail("topic '" + topics.lidar + "': two scans stamped " +
                 std::to_string(order[k].first) + " s");
        }
        sorted.push_back(scans[order[k].second]);
        sorted_layouts.push_back(layouts[order[k].second]);
        record.groundtruth.push_back({order[k].first, Eigen::Isometry3d::Identity()});
    }
    scans = std::move(sorted);
    layouts = std::move(sorted_layouts);
    record.frames = static_cast<int>(scans.size());
    for (std::size_t i = 0; i < imu.size(); ++i) {
        const Imu& m = imu[i].msg;
        ImuRecord r;
        r.t = FlightTime(imu[i].ns, epoch_ns);
        r.gyro =
            Eigen::Vector3d(m.angular_velocity[0], m.angular_velocity[1], m.angular_velocity[2]);
        r.accel = Eigen::Vector3d(m.linear_acceleration[0], m.linear_acceleration[1],
                                  m.linear_acceleration[2]);
        if (!r.gyro.allFinite() || !r.accel.allFinite()) {
            throw io::DataError(Where(topics.imu, i), 0,
                                "angular_velocity or linear_acceleration is not finite");
        }
        record.imu.push_back(r);
    }
    auto by_time = [](const ImuRecord& a, const ImuRecord& b) { return a.t < b.t; };
    std::stable_sort(record.imu.begin(), record.imu.end(), by_time);
    record.imu.erase(std::unique(record.imu.begin(), record.imu.end(),
                                 [](const ImuRecord& a, const ImuRecord& b) { return a.t == b.t; }),
                     record.imu.end());
    if (!meta && !imu_frame.empty() && imu_frame != lidar_frame) {
        const auto T_lidar_imu = tree.Lookup(lidar_frame, imu_frame);
        if (!T_lidar_imu) {
            Fail(std::string(kTfStaticTopic) + ": no transform between '" + lidar_frame +
                 "' (the lidar topic's frame) and '" + imu_frame + "' (the IMU topic's frame)");
        }
        record.T_body_imu = *T_lidar_imu;
    }
    if (!meta && record.groundtruth.size() > 1) {
        std::vector<double> steps;
        for (std::size_t k = 1; k < record.groundtruth.size(); ++k) {
            steps.push_back(record.groundtruth[k].t - record.groundtruth[k - 1].t);
        }
        std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
        record.scan_period_s = steps[steps.size() / 2];
    }
    std::vector<io::StampedPose>& gt = record.trajectory;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        gt.push_back(PoseSample(FlightTime(poses[i].ns, epoch_ns), poses[i].pose,
                                Where(topics.ground_truth, i)));
    }
    std::stable_sort(gt.begin(), gt.end(),
                     [](const io::StampedPose& a, const io::StampedPose& b) { return a.t < b.t; });
    if (!gt_child.empty() && gt_child != lidar_frame) {
        const auto T_child_lidar = tree.Lookup(gt_child, lidar_frame);
        if (!T_child_lidar) {
            Fail(std::string(kTfStaticTopic) + ": no transform from '" + gt_child + "' (" +
                 topics.ground_truth + "'s child frame) to '" + lidar_frame +
                 "' (the lidar topic's frame)");
        }
        for (io::StampedPose& p : gt) p.T = p.T * *T_child_lidar;
    }
    for (io::StampedPose& s : record.groundtruth) {
        const auto it = std::lower_bound(
            gt.begin(), gt.end(), s.t, [](const io::StampedPose& p, double t) { return p.t < t; });
        s.T = it != gt.end() && it->t == s.t ? it->T : io::InterpolatePose(gt, s.t);
    }
    imu.clear();
    poses.clear();
}

McapReader::McapReader(const std::string& path, const BagTopics& topics)
    : impl_(std::make_unique<Impl>(path)) {
    Impl& d = *impl_;
    d.topics = topics;
    d.file.ReadAll(
        [&d](const mcap_io::Message& m, const mcap_io::MessageRef& ref) { d.Take(m, ref); });
    d.Finish();
}

McapReader::~McapReader() = default;

const FlightRecord& McapReader::record() const { return impl_->record; }

int McapReader::next_index() const { return impl_->next; }

RecordedFrame McapReader::Next() {
    Impl& d = *impl_;
    if (d.next >= d.record.frames) {
        throw std::out_of_range("frame " + std::to_string(d.next) + " of " +
                                std::to_string(d.record.frames));
    }
    RecordedFrame f;
    f.index = d.next;
    f.t_start = d.record.groundtruth[d.next].t;
    const std::string scan = "topic '" + d.topics.lidar + "': scan " + std::to_string(d.next);
    const std::vector<std::uint8_t> bytes = d.file.Data(d.scans[d.next]);
    PointCloud2 cloud;
    Decode(bytes.data(), bytes.size(), d.file.path() + ": " + scan, &cloud);
    f.points = ToScanPoints(cloud, d.layouts[d.next], f.t_start, d.file.path() + ": " + scan);
    CheckPointTimes(f.points, d.record.scan_period_s, d.file.path(), scan);
    ++d.next;
    return f;
}

}  // namespace spanbench::sim
