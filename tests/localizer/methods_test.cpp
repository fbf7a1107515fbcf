// Every method through the common interface: tracking a synthetic flight against ground truth,
// empty scans, factory errors, and the shipped configs.
#include <gtest/gtest.h>

#include <cstdio>

#include "scenes.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/cloud.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/motion.hpp"
#include "synthetic_flight.hpp"

namespace spanbench::localizer {
namespace {

struct Bound {
    const char* method;
    double trans_m, rot_deg;  // largest error over the flight
};

class Methods : public testing::TestWithParam<Bound> {};

PriorMap MapOf(const synthetic::Flight& f) {
    PriorMap m;
    m.towers = VoxelDownsample(f.world_points, 0.3);
    m.voxel_m = 0.3;
    return m;
}

TEST_P(Methods, TracksSyntheticFlight) {
    synthetic::FlightConfig fc;
    fc.frames = 15;
    fc.max_range_m = 32.0;
    const synthetic::Flight f = synthetic::MakeFlight(fc);
    const PriorMap map = MapOf(f);
    LocalizerInit init;
    init.T_map_lidar0 = f.groundtruth[0];
    init.v_map0 = (f.groundtruth[1].translation() - f.groundtruth[0].translation()) / 0.1;
    auto loc = MakeLocalizer(GetParam().method, YAML::Node(), "<defaults>", map, init);
    double max_t = 0.0, max_r = 0.0;
    int lost = 0;
    for (std::size_t k = 0; k < f.frames.size(); ++k) {
        const double t0 = k == 0 ? -1.0 : f.frames[k - 1].t_start + 0.1;
        const auto imu = f.ImuBetween(t0, f.frames[k].t_start + 0.1);
        const FrameResult r = loc->process(f.frames[k], imu);
        lost += r.status == Status::kLost;
        max_t =
            std::max(max_t, (r.T_map_lidar.translation() - f.groundtruth[k].translation()).norm());
        max_r = std::max(max_r, Eigen::AngleAxisd(r.T_map_lidar.rotation().transpose() *
                                                  f.groundtruth[k].rotation())
                                        .angle() *
                                    180 / M_PI);
    }
    std::printf("%s: max translation error %.3f m, max rotation error %.3f deg\n",
                GetParam().method, max_t, max_r);
    EXPECT_EQ(lost, 0);
    EXPECT_LT(max_t, GetParam().trans_m);
    EXPECT_LT(max_r, GetParam().rot_deg);
}

TEST_P(Methods, EmptyScanIsLostNotAnException) {
    const synthetic::Flight f = synthetic::MakeFlight({});
    const PriorMap map = MapOf(f);
    auto loc = MakeLocalizer(GetParam().method, YAML::Node(), "<defaults>", map, {});
    LidarFrame empty;
    FrameResult r;
    ASSERT_NO_THROW(r = loc->process(empty, {}));
    EXPECT_EQ(r.status, Status::kLost);
    empty.t_start = 0.1;
    empty.points.resize(3);  // three points at the origin: cropped away
    ASSERT_NO_THROW(r = loc->process(empty, {}));
    EXPECT_NE(r.status, Status::kOk);
    EXPECT_TRUE(r.T_map_lidar.matrix().allFinite());
}

TEST_P(Methods, ShippedConfigLoads) {
    const std::string file =
        std::string(SPANBENCH_SOURCE_DIR) + "/configs/localizer/" + GetParam().method + ".yaml";
    EXPECT_NO_THROW(MakeLocalizerFromFile(GetParam().method, file, PriorMap{}, {}));
}

TEST_P(Methods, UnknownConfigKeyNamesFileLineKey) {
    config::Reader r = config::Reader::FromString("scan:\n  max_range_m: 40\n  voxle_m: 1\n");
    try {
        MakeLocalizer(GetParam().method, r.node(), "bad.yaml", PriorMap{}, {});
        FAIL();
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.file(), "bad.yaml");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "scan.voxle_m");
    }
}

INSTANTIATE_TEST_SUITE_P(
    All, Methods,
    // csm holds roll/pitch, so its rotation error is the flight's roll (1.7 deg). The synthetic
    // scene has no wires, so secant never corrects and tracks as imu_csm does (0.017 m, 0.01 deg).
    testing::Values(Bound{"csm", 0.4, 2.5}, Bound{"imu_csm", 0.15, 0.3}, Bound{"ndt", 0.05, 0.1},
                    Bound{"gicp", 0.05, 0.1}, Bound{"secant", 0.05, 0.05}),
    [](const auto& p) { return std::string(p.param.method); });

TEST(Methods, SecantWithoutWiresIsImuCsm) {
    // No wire in the map: no key frame can be corrected, so every estimate is imu_csm's (with
    // secant's acceleration-compensated tilt filter, and without the online gyro bias, which
    // secant takes from key frames only).
    synthetic::FlightConfig fc;
    fc.frames = 15;
    fc.max_range_m = 32.0;
    const synthetic::Flight f = synthetic::MakeFlight(fc);
    const PriorMap map = MapOf(f);
    LocalizerInit init;
    init.T_map_lidar0 = f.groundtruth[0];
    init.v_map0 = (f.groundtruth[1].translation() - f.groundtruth[0].translation()) / 0.1;
    auto secant = MakeLocalizer(DefaultConfig("secant"), map, init);
    auto imu_csm_config = std::get<ImuCsmLocalizerConfig>(DefaultConfig("imu_csm"));
    imu_csm_config.motion.tilt_compensates_acceleration = true;
    imu_csm_config.motion.bias.online = false;
    auto imu_csm = MakeLocalizer(imu_csm_config, map, init);
    for (std::size_t k = 0; k < f.frames.size(); ++k) {
        const double t0 = k == 0 ? -1.0 : f.frames[k - 1].t_start + 0.1;
        const auto imu = f.ImuBetween(t0, f.frames[k].t_start + 0.1);
        const FrameResult a = secant->process(f.frames[k], imu);
        const FrameResult b = imu_csm->process(f.frames[k], imu);
        EXPECT_EQ(a.T_map_lidar.matrix(), b.T_map_lidar.matrix()) << "frame " << k;
        EXPECT_EQ(a.iterations, b.iterations) << "frame " << k;
    }
}

TEST(Factory, UnknownMethodIsAConfigError) {
    EXPECT_THROW(MakeLocalizer("slam9000", YAML::Node(), "x.yaml", PriorMap{}, {}),
                 config::ConfigError);
}

TEST(Motion, DeskewUndoesConstantMotion) {
    // A point seen at the end of a revolution while the sensor moved 1 m forward and turned
    // 5 deg lands where the start frame would have seen it.
    LidarFrame f;
    LidarPoint p;
    p.p = Eigen::Vector3f(10, 0, 0);
    p.time_s = 0.1f;
    f.points.push_back(p);
    const Eigen::Isometry3d motion = test::Pose(1, 0, 0, 5);
    const auto out = Deskew(f, motion, 0.1);
    EXPECT_TRUE(out[0].isApprox((motion * Eigen::Vector3d(10, 0, 0)).cast<float>(), 1e-5f));
}

}  // namespace
}  // namespace spanbench::localizer

namespace spanbench::localizer {
namespace {

TEST(Motion, GyroRelativeRotationAndTiltMatchTruth) {
    synthetic::FlightConfig fc;
    const synthetic::Flight f = synthetic::MakeFlight(fc);
    LocalizerInit init;
    init.T_map_lidar0 = f.groundtruth[0];
    MotionModel m(MotionConfig{}, init);
    // Feed the IMU frame by frame with true corrections, as a localizer would.
    for (std::size_t k = 0; k < f.frames.size(); ++k) {
        m.AddImu(f.ImuBetween(k ? f.frames[k - 1].t_start : -1.0, f.frames[k].t_start));
        m.Correct(f.frames[k].t_start, f.groundtruth[k]);
    }
    m.AddImu(f.ImuBetween(f.frames.back().t_start, 10.0));
    for (double t : {2.5, 3.0, 3.5}) {  // within the 2 s of history kept
        const Eigen::Isometry3d truth =
            synthetic::PoseAt(fc, t).inverse() * synthetic::PoseAt(fc, t + 0.1);
        const Eigen::Isometry3d rel = m.Relative(t, t + 0.1);
        const double err = Eigen::AngleAxisd(rel.rotation().transpose() * truth.rotation()).angle();
        EXPECT_LT(err, 1e-4) << "t = " << t;
        const Eigen::Matrix3d tilt_err =
            TiltOf(m.Attitude(t)).transpose() * TiltOf(synthetic::PoseAt(fc, t).rotation());
        EXPECT_LT(Eigen::AngleAxisd(tilt_err).angle() * 180 / M_PI, 0.3) << "t = " << t;
    }
}

TEST(Motion, AccelerometerIntegrationPredictsConstantAcceleration) {
    // Turning at 0.2 rad/s while accelerating at a constant a: the accelerometer measures
    // R^T (a + g); integrating it (gravity removed) predicts p0 + v0 t + a t^2 / 2.
    const Eigen::Vector3d a(0.5, -0.2, 0.1), v0(1.0, 0.0, 0.0), g(0, 0, 9.80665);
    const double rate = 0.2;
    LocalizerInit init;
    init.v_map0 = v0;
    const auto pose = [&](double t) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(rate * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        T.translation() = v0 * t + 0.5 * a * t * t;
        return T;
    };
    for (bool accel : {true, false}) {
        MotionConfig mc;
        mc.accel_velocity = accel;
        MotionModel m(mc, init);
        std::vector<ImuSample> imu;
        for (int k = 0; k <= 400; ++k) {
            ImuSample s;
            s.t = k * 0.005;
            s.gyro = Eigen::Vector3d(0, 0, rate);
            s.accel = pose(s.t).rotation().transpose() * (a + g);
            imu.push_back(s);
        }
        m.AddImu(imu);
        m.Correct(1.0, pose(1.0));
        const double err = (m.Predict(1.5).translation() - pose(1.5).translation()).norm();
        if (accel) {
            EXPECT_LT(err, 1e-6);
        } else {
            EXPECT_GT(err, 0.05);  // constant velocity from the one finite difference
        }
    }
}

}  // namespace
}  // namespace spanbench::localizer
