// Flights as ROS bags: the export read back is the recording bit for bit (record, scans and
// every method's estimate, in process and through `spanbench localize --bag`), an independent
// reader (python3-rosbag) sees the driver's layout, and bad bags are exit 2 naming what is
// missing.
#include "spanbench/sim/rosbag.hpp"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "bag_fixture.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::bag_test {
namespace {

bool SamePose(const io::StampedPose& a, const io::StampedPose& b) {
    return a.t == b.t && a.T.matrix() == b.T.matrix();
}

const char* kMethods[] = {"csm", "imu_csm", "ndt", "gicp", "secant", "secant_plus"};

using BagRoundTrip = BagFlight;

TEST_F(BagRoundTrip, RecordAndScansReadBackBitForBit) {
    sim::FlightReader folder(Shared("flight"));
    sim::BagReader bag(Shared("flight.bag"));
    const sim::FlightRecord &a = folder.record(), &b = bag.record();
    ASSERT_EQ(a.frames, 20);
    ASSERT_EQ(b.frames, a.frames);
    EXPECT_EQ(b.scan_period_s, a.scan_period_s);
    EXPECT_EQ(b.T_body_lidar.matrix(), a.T_body_lidar.matrix());
    EXPECT_EQ(b.T_body_imu.matrix(), a.T_body_imu.matrix());
    EXPECT_EQ(b.world_dir, a.world_dir);
    for (int k = 0; k < a.frames; ++k) EXPECT_TRUE(SamePose(a.groundtruth[k], b.groundtruth[k]));
    ASSERT_EQ(b.imu.size(), a.imu.size());
    for (std::size_t i = 0; i < a.imu.size(); ++i) {
        ASSERT_EQ(b.imu[i].t, a.imu[i].t) << i;
        ASSERT_EQ(b.imu[i].gyro, a.imu[i].gyro) << i;
        ASSERT_EQ(b.imu[i].accel, a.imu[i].accel) << i;
    }
    for (int k = 0; k < a.frames; ++k) {
        const sim::RecordedFrame x = folder.Next(), y = bag.Next();
        ASSERT_EQ(y.index, x.index);
        ASSERT_EQ(y.t_start, x.t_start);
        ASSERT_EQ(y.points.size(), x.points.size()) << k;
        ASSERT_GT(x.points.size(), 100u);
        for (std::size_t i = 0; i < x.points.size(); ++i) {
            const sim::ScanPoint &p = x.points[i], &q = y.points[i];
            ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z && p.intensity == q.intensity &&
                        p.ring == q.ring && p.time == q.time)
                << "frame " << k << " point " << i;
        }
    }
    EXPECT_THROW(bag.Next(), std::out_of_range);
}

std::string TumText(const std::vector<io::StampedPose>& poses) {
    std::string text;
    for (const io::StampedPose& p : poses) text += io::FormatTumLine(p);
    return text;
}

// The bag reproduces the folder's estimates, every method, in process...
TEST_F(BagRoundTrip, EveryMethodGivesByteIdenticalTumFromTheBag) {
    const localizer::PriorMap map = localizer::LoadMap(Shared("map"));
    std::vector<loop::MethodSpec> methods;
    for (const char* m : kMethods) {
        methods.push_back({m, std::string("configs/localizer/") + m + ".yaml", {}});
    }
    sim::FlightReader folder(Shared("flight"));
    sim::BagReader bag(Shared("flight.bag"));
    const auto a = loop::Localize(folder, methods, map);
    const auto b = loop::Localize(bag, methods, map);
    for (std::size_t m = 0; m < methods.size(); ++m) {
        const std::string tum = TumText(loop::StoredEstimate(a[m]));
        EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 20) << methods[m].name;
        EXPECT_EQ(TumText(loop::StoredEstimate(b[m])), tum) << methods[m].name;
    }
}

// ... and through `spanbench localize --bag` against `--flight`, the files byte for byte.
TEST_F(BagRoundTrip, LocalizeCommandGivesByteIdenticalTum) {
    for (const char* m : {"gicp", "secant_plus"}) {
        const std::string common = std::string(" --map ") + Shared("map") + " --method " + m;
        const CliRun f =
            Cli("localize --flight " + Shared("flight") + common + " --out " + Path("est_flight"));
        ASSERT_EQ(f.code, 0) << f.output;
        const CliRun b =
            Cli("localize --bag " + Shared("flight.bag") + common + " --out " + Path("est_bag"));
        ASSERT_EQ(b.code, 0) << b.output;
        const std::string name = std::string("estimate_") + m + ".tum";
        const std::string tum = Read(dir_ / "est_flight" / name);
        EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 20) << m;
        EXPECT_EQ(Read(dir_ / "est_bag" / name), tum) << m;
    }
}

// A bag as others record it: no /spanbench/meta, so the times are the stamps (exported with
// epoch 0 here, so they are the flight's), the extrinsic comes from /tf_static and the scan
// period from the stamps; the estimates agree with the folder's to rounding. Its ground truth of
// the body (/tf's map -> base_link as Odometry) is moved to the lidar by /tf_static.
TEST_F(BagRoundTrip, ForeignBagTakesTheExtrinsicFromTfStatic) {
    Must("export --flight " + Shared("flight") + " --format rosbag --epoch 0 --out " +
         Path("epoch0.bag"));
    {
        rosbag::Bag in(Path("epoch0.bag"));
        rosbag::Bag out(Path("foreign.bag"), rosbag::bagmode::Write);
        for (const rosbag::MessageInstance& m : rosbag::View(in)) {
            if (m.getTopic() != "/spanbench/meta") out.write(m.getTopic(), m.getTime(), m);
            if (m.getTopic() != "/tf") continue;
            const auto tf = m.instantiate<tf2_msgs::TFMessage>();
            const geometry_msgs::TransformStamped& t = tf->transforms.at(0);
            nav_msgs::Odometry o;
            o.header = t.header;
            o.child_frame_id = t.child_frame_id;  // base_link
            o.pose.pose.position.x = t.transform.translation.x;
            o.pose.pose.position.y = t.transform.translation.y;
            o.pose.pose.position.z = t.transform.translation.z;
            o.pose.pose.orientation = t.transform.rotation;
            out.write("/gt_body", m.getTime(), o);
        }
    }
    sim::FlightReader folder(Shared("flight"));
    sim::BagReader bag(Path("foreign.bag"));
    const sim::FlightRecord &a = folder.record(), &b = bag.record();
    EXPECT_NEAR(b.scan_period_s, a.scan_period_s, 1e-9);
    EXPECT_EQ(b.world_dir, "");
    const Eigen::Isometry3d T_imu_lidar_a = a.T_body_imu.inverse() * a.T_body_lidar;
    const Eigen::Isometry3d T_imu_lidar_b = b.T_body_imu.inverse() * b.T_body_lidar;
    EXPECT_LT((T_imu_lidar_a.matrix() - T_imu_lidar_b.matrix()).norm(), 1e-12);
    const localizer::PriorMap empty;  // csm and imu_csm need none
    const std::vector<loop::MethodSpec> methods = {
        {"imu_csm", "configs/localizer/imu_csm.yaml", {}}};
    const auto ra = loop::Localize(folder, methods, empty);
    const auto rb = loop::Localize(bag, methods, empty);
    ASSERT_EQ(rb[0].estimate.size(), ra[0].estimate.size());
    for (std::size_t k = 0; k < ra[0].estimate.size(); ++k) {
        const auto &p = ra[0].estimate[k], &q = rb[0].estimate[k];
        EXPECT_EQ(q.t, p.t);
        EXPECT_LT((p.T.translation() - q.T.translation()).norm(), 1e-6) << k;
    }
    sim::BagReader body(Path("foreign.bag"), {"/velodyne_points", "/imu", "/gt_body"});
    ASSERT_EQ(body.record().groundtruth.size(), a.groundtruth.size());
    for (std::size_t k = 0; k < a.groundtruth.size(); ++k) {
        const io::StampedPose &p = a.groundtruth[k], &q = body.record().groundtruth[k];
        EXPECT_EQ(q.t, p.t);
        EXPECT_LT((p.T.matrix() - q.T.matrix()).norm(), 1e-8) << k;
    }
}

// python3-rosbag (the ROS reference reader, not our code) sees the topics, counts, the
// Velodyne driver's fields and the flight's stamps.
TEST_F(BagRoundTrip, PythonRosbagReadsTheDriverLayout) {
    if (std::string(SPANBENCH_ROSBAG_PYTHON).empty()) {
        GTEST_SKIP() << "no python3 with the rosbag module (Debian python3-rosbag; tools/run "
                        "installs it): the independent reader check did not run";
    }
    const CliRun r = Shell(std::string(SPANBENCH_ROSBAG_PYTHON) + " tests/sim/read_bag.py " +
                           Shared("flight.bag") + " " + Shared("flight"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: 20 scans"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace spanbench::bag_test
