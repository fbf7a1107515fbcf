// The bag export's options: stamps count from an epoch (the default's: no stamp is 0; a given
// one's bag reads back as the flight, bit for bit), the IMU covariances are the noise model's
// white-noise variance, --no-tf leaves /tf out, and bad values are exit 2 naming the option.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdint>
#include <sstream>

#include "bag_fixture.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::bag_test {
namespace {

using BagExport = BagFlight;

constexpr std::int64_t kNs = 1000000000;

std::int64_t Ns(const ros::Time& t) { return std::int64_t(t.sec) * kNs + t.nsec; }

// A flight time (a 9-decimal number as its file holds it) in nanoseconds.
std::int64_t FlightNs(double t) { return std::llround(t * 1e9); }

// The stamps every message of `bag_path` carries against the flight's times + `epoch_ns`; the
// /tf messages counted into `*tf`.
void ExpectStampsFromEpoch(const std::string& bag_path, const sim::FlightReader& flight,
                           std::int64_t epoch_ns, std::size_t* tf) {
    rosbag::Bag bag(bag_path);
    std::size_t imu = 0, scans = 0, truth = 0;
    *tf = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
        EXPECT_GT(Ns(m.getTime()), 0) << m.getTopic();
        if (const auto i = m.instantiate<sensor_msgs::Imu>()) {
            ASSERT_LT(imu, flight.imu().size());
            ASSERT_EQ(Ns(i->header.stamp), epoch_ns + FlightNs(flight.imu()[imu++].t));
        } else if (const auto c = m.instantiate<sensor_msgs::PointCloud2>()) {
            ASSERT_LT(scans, flight.groundtruth().size());
            ASSERT_EQ(Ns(c->header.stamp), epoch_ns + FlightNs(flight.groundtruth()[scans++].t));
        } else if (const auto o = m.instantiate<nav_msgs::Odometry>()) {
            ASSERT_LT(truth, flight.groundtruth().size());
            ASSERT_EQ(Ns(o->header.stamp), epoch_ns + FlightNs(flight.groundtruth()[truth++].t));
        } else if (const auto t = m.instantiate<tf2_msgs::TFMessage>()) {
            if (m.getTopic() == "/tf") ++*tf;
            for (const auto& x : t->transforms) EXPECT_GT(Ns(x.header.stamp), 0) << m.getTopic();
        }
    }
    EXPECT_EQ(imu, flight.imu().size());
    EXPECT_EQ(scans, flight.groundtruth().size());
    EXPECT_EQ(truth, flight.groundtruth().size());
}

std::string MetaText(const std::string& bag_path) {
    rosbag::Bag bag(bag_path);
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery("/spanbench/meta"))) {
        return m.instantiate<std_msgs::String>()->data;
    }
    return "";
}

TEST_F(BagExport, DefaultStampsStartAtTheEpochAndNoneIsZero) {
    EXPECT_EQ(sim::kDefaultBagEpochNs, 1700000000 * kNs);
    sim::FlightReader flight(Shared("flight"));
    ASSERT_EQ(flight.groundtruth().front().t, 0.0);  // the case ROS 1 tf misreads
    std::size_t tf = 0;
    ExpectStampsFromEpoch(Shared("flight.bag"), flight, 1700000000 * kNs, &tf);
    EXPECT_EQ(tf, flight.groundtruth().size());
    const std::string meta = MetaText(Shared("flight.bag"));
    EXPECT_EQ(meta, Read(fs::path(Shared("flight")) / "meta.yaml") +
                        "bag_epoch_s: 1700000000.000000000\n");
}

// A fractional epoch (its nanoseconds carry into the seconds) without /tf: the reader gives the
// flight's times and poses back bit for bit, as python3-rosbag sees the stamps.
TEST_F(BagExport, NonZeroEpochWithoutTfReadsBackBitForBit) {
    const std::string epoch = "1234567890.987654321";
    Must("export --flight " + Shared("flight") + " --format rosbag --no-tf --epoch " + epoch +
         " --out " + Path("epoch.bag"));
    sim::FlightReader flight(Shared("flight"));
    std::size_t tf = 0;
    ExpectStampsFromEpoch(Path("epoch.bag"), flight, 1234567890 * kNs + 987654321, &tf);
    EXPECT_EQ(tf, 0u);
    {
        rosbag::Bag bag(Path("epoch.bag"));
        EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/tf")).size(), 0u);
        EXPECT_EQ(rosbag::View(bag, rosbag::TopicQuery("/tf_static")).size(), 1u);
    }

    sim::BagReader bag(Path("epoch.bag"));
    const sim::FlightRecord &a = flight.record(), &b = bag.record();
    ASSERT_EQ(b.frames, a.frames);
    for (int k = 0; k < a.frames; ++k) {
        EXPECT_EQ(b.groundtruth[k].t, a.groundtruth[k].t) << k;
        EXPECT_EQ(b.groundtruth[k].T.matrix(), a.groundtruth[k].T.matrix()) << k;
    }
    ASSERT_EQ(b.imu.size(), a.imu.size());
    for (std::size_t i = 0; i < a.imu.size(); ++i) {
        ASSERT_EQ(b.imu[i].t, a.imu[i].t) << i;
        ASSERT_EQ(b.imu[i].gyro, a.imu[i].gyro) << i;
    }
    for (int k = 0; k < a.frames; ++k) {
        const sim::RecordedFrame x = flight.Next(), y = bag.Next();
        ASSERT_EQ(y.t_start, x.t_start);
        ASSERT_EQ(y.points.size(), x.points.size());
        for (std::size_t i = 0; i < x.points.size(); ++i)
            ASSERT_EQ(y.points[i].time, x.points[i].time);
    }

    if (std::string(SPANBENCH_ROSBAG_PYTHON).empty()) return;  // the driver-layout test says so
    const CliRun r = Shell(std::string(SPANBENCH_ROSBAG_PYTHON) + " tests/sim/read_bag.py " +
                           Path("epoch.bag") + " " + Shared("flight") + " " + epoch + " no-tf");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ok: 20 scans"), std::string::npos) << r.output;
}

// sensor_msgs/Imu's covariances: the per-sample variance of the white noise the simulator draws,
// (vibration x density)^2 x rate on the diagonal, for the ADIS16448 the flight flew with a
// vibration multiplier of 2.5 written into (a copy of) its meta.yaml.
TEST_F(BagExport, ImuCovarianceIsTheWhiteNoiseVariance) {
    const fs::path copy = Path("vibrating");
    fs::copy(Shared("flight"), copy, fs::copy_options::recursive);
    std::string meta = Read(copy / "meta.yaml");
    for (const char* key :
         {"  name: adis16448\n  rate_hz: 200\n", "  gyroscope_noise_density: 0.00016968\n",
          "  accelerometer_noise_density: 0.002\n"}) {
        ASSERT_NE(meta.find(key), std::string::npos) << key << " not in\n" << meta;
    }
    const std::string one = "  vibration_multiplier: 1\n";
    const std::size_t at = meta.find(one);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(meta.find(one, at + 1), std::string::npos);
    bad_input::Write(copy / "meta.yaml",
                     meta.replace(at, one.size(), "  vibration_multiplier: 2.5\n"));
    Must("export --flight " + copy.string() + " --format rosbag --out " + Path("vib.bag"));

    const double gyro = std::pow(2.5 * 1.6968e-4, 2) * 200.0;  // (rad/s)^2
    const double accel = std::pow(2.5 * 2.0e-3, 2) * 200.0;    // (m/s^2)^2
    rosbag::Bag bag(Path("vib.bag"));
    std::size_t n = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/imu"))) {
        const auto imu = m.instantiate<sensor_msgs::Imu>();
        ASSERT_TRUE(imu);
        EXPECT_EQ(imu->orientation_covariance[0], -1.0);  // REP 145: no orientation
        for (int i = 0; i < 9; ++i) {
            const bool diagonal = i % 4 == 0;
            ASSERT_DOUBLE_EQ(imu->angular_velocity_covariance[i], diagonal ? gyro : 0.0) << i;
            ASSERT_DOUBLE_EQ(imu->linear_acceleration_covariance[i], diagonal ? accel : 0.0) << i;
        }
        ++n;
    }
    EXPECT_GT(n, 100u);
}

TEST_F(BagExport, BadEpochOrRosbagOptionsElsewhereAreExit2) {
    const std::string to = " --flight " + Shared("flight") + " --out ";
    for (const char* e : {"soon", "-1", "1e9", "1.", ".5", "4294967296", "1.1234567890"}) {
        bad_input::ExpectRefused(
            Cli("export --format rosbag --epoch " + std::string(e) + to + Path("bad.bag")),
            {"--epoch", e});
    }
    // The flight's last stamps would pass 2^32 s: refused, nothing written.
    bad_input::ExpectRefused(
        Cli("export --format rosbag --epoch 4294967295" + to + Path("late.bag")),
        {"outside a ROS stamp's range"});
    EXPECT_FALSE(fs::exists(Path("late.bag")));
    bad_input::ExpectRefused(Cli("export --format kitti --no-tf" + to + Path("kitti")),
                             {"--no-tf", "--format rosbag"});
    bad_input::ExpectRefused(Cli("export --format kitti --epoch 5" + to + Path("kitti")),
                             {"--epoch", "--format rosbag"});
}

// A pipeline's estimate of the bag is stamped from the bag's epoch: the ground truth so stamped
// scores every frame, and perfectly, with score --epoch, and no frame without.
TEST_F(BagExport, ScoreEpochSubtractsTheBagsEpochFromAnEstimate) {
    const sim::FlightReader flight(Shared("flight"));
    std::istringstream in(Read(fs::path(Shared("flight")) / "groundtruth.tum"));
    std::string tum;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const std::size_t dot = line.find('.');
        tum +=
            std::to_string(1700000000 + std::stoll(line.substr(0, dot))) + line.substr(dot) + "\n";
    }
    bad_input::Write(Path("ros.tum"), tum);
    const std::string common = "score --world " + flight.world_dir() + " --flight " +
                               Shared("flight") + " --estimate " + Path("ros.tum");
    const CliRun on = Cli(common + " --epoch 1700000000");
    ASSERT_EQ(on.code, 0) << on.output;
    EXPECT_NE(on.output.find("ros: 20 frames (0 unmatched)"), std::string::npos) << on.output;
    EXPECT_NE(on.output.find("ATE [m]   all mean 0.000 rmse 0.000 max 0.000"), std::string::npos)
        << on.output;
    const CliRun off = Cli(common);
    EXPECT_NE(off.output.find("ros: 0 frames (20 unmatched)"), std::string::npos) << off.output;
    bad_input::ExpectRefused(Cli(common + " --epoch soon"), {"--epoch", "soon"});
}

}  // namespace
}  // namespace spanbench::bag_test
