// Bags as other drivers write them (Ouster's fields, PoseStamped ground truth), bad bags (exit 2
// naming the topic, field or file) and the KITTI export against the odometry devkit's layout.
#include <geometry_msgs/PoseStamped.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>

#include "bag_fixture.hpp"
#include "spanbench/sim/kitti.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::bag_test {
namespace {

struct Field {
    const char* name;
    std::uint32_t offset;
    std::uint8_t type;
};

// A one-row cloud of `n` points with `fields` in `step` bytes a point; fill(i, point) writes
// point i.
template <class Fill>
sensor_msgs::PointCloud2 Cloud(double t, std::vector<Field> fields, std::uint32_t step, int n,
                               Fill fill) {
    sensor_msgs::PointCloud2 c;
    c.header.stamp = ros::Time(t);
    c.header.frame_id = "os_sensor";
    for (const Field& f : fields) {
        sensor_msgs::PointField pf;
        pf.name = f.name;
        pf.offset = f.offset;
        pf.datatype = f.type;
        pf.count = 1;
        c.fields.push_back(pf);
    }
    c.height = 1;
    c.width = n;
    c.point_step = step;
    c.row_step = step * n;
    c.data.assign(c.row_step, 0);
    for (int i = 0; i < n; ++i) fill(i, c.data.data() + i * step);
    return c;
}

// Three scans at 10 Hz from `cloud(k)`, IMU at 100 Hz in the cloud's frame, PoseStamped truth.
template <class MakeCloud>
void WriteBag(const std::string& path, MakeCloud cloud) {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 30; ++i) {
        sensor_msgs::Imu m;
        m.header.stamp = ros::Time(100.0 + 0.01 * i);
        m.header.frame_id = "os_sensor";
        m.linear_acceleration.z = 9.81;
        bag.write("/os_imu", m.header.stamp, m);
    }
    for (int k = 0; k < 3; ++k) {
        geometry_msgs::PoseStamped p;
        p.header.stamp = ros::Time(100.0 + 0.1 * k);
        p.pose.position.x = 2.0 * k;
        p.pose.orientation.w = 1.0;
        bag.write("/gt", p.header.stamp, p);
        const sensor_msgs::PointCloud2 c = cloud(k);
        bag.write("/os_cloud", c.header.stamp, c);
    }
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();

using sensor_msgs::PointField;

// Ouster's layout: x y z (float32, padded to 16), intensity float32, t uint32 (ns after the
// scan start), reflectivity uint16, ring uint8; organized clouds carry NaN points.
sensor_msgs::PointCloud2 OusterCloud(int k) {
    return Cloud(100.0 + 0.1 * k,
                 {{"x", 0, PointField::FLOAT32},
                  {"y", 4, PointField::FLOAT32},
                  {"z", 8, PointField::FLOAT32},
                  {"intensity", 16, PointField::FLOAT32},
                  {"t", 20, PointField::UINT32},
                  {"reflectivity", 24, PointField::UINT16},
                  {"ring", 26, PointField::UINT8}},
                 48, 4, [](int i, std::uint8_t* p) {
                     const float xyz[3] = {i == 2 ? kNaN : 1.0f + i, 2.0f, 3.0f};
                     const float intensity = 10.0f * i;
                     const std::uint32_t t = 25000000u * i;  // 25 ms steps
                     const std::uint8_t ring = static_cast<std::uint8_t>(i + 5);
                     std::memcpy(p, xyz, 12);
                     std::memcpy(p + 16, &intensity, 4);
                     std::memcpy(p + 20, &t, 4);
                     std::memcpy(p + 26, &ring, 1);
                 });
}

const sim::BagTopics kOuster{"/os_cloud", "/os_imu", "/gt"};

using BadBag = BagFlight;

TEST_F(BadBag, OusterFieldsAndPoseStampedTruthAreRead) {
    WriteBag(Path("ouster.bag"), OusterCloud);
    sim::BagReader bag(Path("ouster.bag"), kOuster);
    const sim::FlightRecord& r = bag.record();
    ASSERT_EQ(r.frames, 3);
    EXPECT_NEAR(r.scan_period_s, 0.1, 1e-9);
    EXPECT_EQ(r.imu.size(), 30u);
    EXPECT_EQ(r.T_body_imu.matrix(), Eigen::Isometry3d::Identity().matrix());  // one frame
    EXPECT_NEAR(r.groundtruth[2].T.translation().x(), 4.0, 1e-9);
    bag.Next();
    const sim::RecordedFrame f = bag.Next();
    EXPECT_DOUBLE_EQ(f.t_start, 100.1);
    ASSERT_EQ(f.points.size(), 3u);  // the NaN point dropped
    EXPECT_EQ(f.points[2].x, 4.0f);
    EXPECT_EQ(f.points[2].intensity, 30.0f);
    EXPECT_EQ(f.points[2].ring, 8);
    EXPECT_FLOAT_EQ(f.points[2].time, 0.075f);
}

TEST_F(BadBag, MissingTopicIsExit2NamingIt) {
    const std::string common = " --map " + Shared("map") + " --method csm --out " + Path("est");
    CliRun r = Cli("localize --bag " + Shared("flight.bag") + " --lidar-topic /os_cloud" + common);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("no topic '/os_cloud'"), std::string::npos) << r.output;
    r = Cli("localize --bag " + Shared("flight.bag") + " --imu-topic /imu/data" + common);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("'/imu/data'"), std::string::npos) << r.output;
    r = Cli("localize --bag " + Shared("flight.bag") + " --gt-topic /imu" + common);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("topic '/imu' is sensor_msgs/Imu"), std::string::npos) << r.output;
    r = Cli("localize --bag " + Shared("flight.bag") + " --flight " + Shared("flight") + common);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("give one of --flight and --bag"), std::string::npos) << r.output;
    r = Cli("localize --flight " + Shared("flight") + " --imu-topic /imu" + common);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--imu-topic needs --bag"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "est"));
}

TEST_F(BadBag, MissingFieldIsExit2NamingTopicAndField) {
    WriteBag(Path("no_y.bag"), [](int k) {
        return Cloud(100.0 + 0.1 * k,
                     {{"x", 0, PointField::FLOAT32}, {"z", 8, PointField::FLOAT32}}, 12, 2,
                     [](int, std::uint8_t*) {});
    });
    const CliRun r = Cli("localize --bag " + Path("no_y.bag") +
                         " --lidar-topic /os_cloud --imu-topic /os_imu --gt-topic /gt --map " +
                         Shared("map") + " --method csm --out " + Path("est"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("topic '/os_cloud' message 0: no field 'y' (fields: x z)"),
              std::string::npos)
        << r.output;
    // A field beyond the point, and data shorter than the cloud, are bad input too.
    WriteBag(Path("short.bag"), [](int k) {
        sensor_msgs::PointCloud2 c = OusterCloud(k);
        c.data.resize(c.data.size() - 1);
        return c;
    });
    EXPECT_THROW(sim::BagReader(Path("short.bag"), kOuster), io::DataError);
    WriteBag(Path("outside.bag"), [](int k) {
        sensor_msgs::PointCloud2 c = OusterCloud(k);
        c.fields[3].offset = 46;  // intensity's 4 bytes past the 48-byte point
        return c;
    });
    EXPECT_THROW(sim::BagReader(Path("outside.bag"), kOuster), io::DataError);
}

// A Velodyne-like cloud (time: float32 seconds after the stamp) whose point 1 has time `t1`.
sensor_msgs::PointCloud2 TimedCloud(int k, float t1) {
    return Cloud(100.0 + 0.1 * k,
                 {{"x", 0, PointField::FLOAT32},
                  {"y", 4, PointField::FLOAT32},
                  {"z", 8, PointField::FLOAT32},
                  {"time", 12, PointField::FLOAT32}},
                 16, 3, [k, t1](int i, std::uint8_t* p) {
                     const float v[4] = {1.0f + i, 2.0f, 3.0f, k == 1 && i == 1 ? t1 : 0.01f * i};
                     std::memcpy(p, v, 16);
                 });
}

TEST_F(BadBag, NaNOrOutOfScanPointTimesAreExit2NamingScanAndPoint) {
    // Once read as they came: a NaN time moved the point along the trajectory's extrapolation.
    for (const auto& [name, t1, what] :
         {std::tuple{"nan_time.bag", kNaN, "time nan s is not a finite number"},
          std::tuple{"late_time.bag", 5.0f, "time 5 s is outside its scan"},
          std::tuple{"early_time.bag", -0.2f, "time -0.2 s is outside its scan"}}) {
        const float t = t1;
        WriteBag(Path(name), [t](int k) { return TimedCloud(k, t); });
        sim::BagReader bag(Path(name), kOuster);
        bag.Next();
        try {
            bag.Next();
            ADD_FAILURE() << name << ": scan 1 read";
        } catch (const io::DataError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(Path(name) + ": topic '/os_cloud': scan 1 point 1: " + what),
                      std::string::npos)
                << m;
        }
        const CliRun r = Cli("localize --bag " + Path(name) +
                             " --lidar-topic /os_cloud --imu-topic /os_imu --gt-topic /gt --map " +
                             Shared("map") + " --method csm --out " + Path("est_time"));
        EXPECT_EQ(r.code, 2) << r.output;
        EXPECT_NE(r.output.find("scan 1 point 1: " + std::string(what)), std::string::npos)
            << r.output;
    }
    // Times within the scan (up to 1.5 periods either side of the stamp) are read.
    WriteBag(Path("in_scan.bag"), [](int k) { return TimedCloud(k, -0.1f); });
    sim::BagReader bag(Path("in_scan.bag"), kOuster);
    bag.Next();
    EXPECT_FLOAT_EQ(bag.Next().points[1].time, -0.1f);
}

TEST_F(BadBag, TruncatedOrForeignFileIsExit2NamingTheFile) {
    const std::string bytes = Read(Shared("flight.bag"));
    for (const std::size_t keep : {bytes.size() / 2, bytes.size() - 100, std::size_t(3000)}) {
        std::ofstream(Path("cut.bag"), std::ios::binary).write(bytes.data(), keep);
        const CliRun r = Cli("localize --bag " + Path("cut.bag") + " --map " + Shared("map") +
                             " --method csm --out " + Path("est"));
        EXPECT_EQ(r.code, 2) << keep << ": " << r.output;
        EXPECT_NE(r.output.find(Path("cut.bag")), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
    const CliRun r = Cli("localize --bag " + Shared("map") + "/map.yaml --map " + Shared("map") +
                         " --method csm --out " + Path("est"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("not a readable ROS 1 bag"), std::string::npos) << r.output;
}

using KittiExport = BagFlight;

std::vector<std::vector<double>> Numbers(const std::string& text, std::vector<std::string>* keys) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream ss(line);
        if (keys) {
            std::string key;
            ss >> key;
            keys->push_back(key);
        }
        rows.emplace_back();
        for (double v; ss >> v;) rows.back().push_back(v);
    }
    return rows;
}

TEST_F(KittiExport, FilesFollowTheDevkitLayout) {
    const CliRun r =
        Cli("export --flight " + Shared("flight") + " --format kitti --out " + Path("kitti"));
    ASSERT_EQ(r.code, 0) << r.output;
    sim::FlightReader flight(Shared("flight"));
    const fs::path k = dir_ / "kitti";
    const auto poses = Numbers(Read(k / "poses.txt"), nullptr);
    const auto times = Numbers(Read(k / "times.txt"), nullptr);
    ASSERT_EQ(poses.size(), 20u);
    ASSERT_EQ(times.size(), 20u);
    const Eigen::Isometry3d Tr = sim::KittiTrVeloToCam();
    const auto& gt = flight.groundtruth();
    for (int i = 0; i < 20; ++i) {
        char name[32];
        std::snprintf(name, sizeof(name), "%06d.bin", i);
        const std::string bin = Read(k / "velodyne" / name);
        const sim::RecordedFrame f = flight.Frame(i);
        ASSERT_EQ(bin.size() % 16, 0u);
        ASSERT_EQ(bin.size() / 16, f.points.size()) << i;
        float first[4];
        std::memcpy(first, bin.data(), 16);
        EXPECT_EQ(first[0], f.points[0].x);
        EXPECT_EQ(first[2], f.points[0].z);
        EXPECT_FLOAT_EQ(first[3], f.points[0].intensity / 100.0f);
        ASSERT_EQ(poses[i].size(), 12u) << "pose line " << i;
        ASSERT_EQ(times[i].size(), 1u);
        EXPECT_NEAR(times[i][0], gt[i].t - gt[0].t, 1e-6);
        // Tr^-1 · P · Tr is the lidar's pose in the first scan's lidar frame.
        Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
        for (int e = 0; e < 12; ++e) P(e / 4, e % 4) = poses[i][e];
        const Eigen::Matrix4d lidar = Tr.inverse().matrix() * P * Tr.matrix();
        const Eigen::Matrix4d want = (gt[0].T.inverse() * gt[i].T).matrix();
        EXPECT_LT((lidar - want).norm(), 1e-6) << i;
    }
    EXPECT_LT((Eigen::Map<const Eigen::Matrix<double, 12, 1>>(poses[0].data()) -
               (Eigen::Matrix<double, 12, 1>() << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0).finished())
                  .norm(),
              1e-12);
    EXPECT_FALSE(fs::exists(k / "velodyne" / "000020.bin"));
    std::vector<std::string> keys;
    const auto calib = Numbers(Read(k / "calib.txt"), &keys);
    EXPECT_EQ(keys, (std::vector<std::string>{"P0:", "P1:", "P2:", "P3:", "Tr:"}));
    for (const auto& row : calib) EXPECT_EQ(row.size(), 12u);
    // A directory that is no KITTI export is never replaced.
    fs::create_directories(dir_ / "mine");
    std::ofstream(dir_ / "mine" / "notes.txt") << "keep";
    const CliRun refused =
        Cli("export --flight " + Shared("flight") + " --format kitti --out " + Path("mine"));
    EXPECT_EQ(refused.code, 2) << refused.output;
    EXPECT_TRUE(fs::exists(dir_ / "mine" / "notes.txt"));
}

}  // namespace
}  // namespace spanbench::bag_test
