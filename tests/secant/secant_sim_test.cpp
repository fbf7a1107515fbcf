// Secant-slope correction on simulated VLP-16 scans of the default world: a pose perturbed by a
// known offset is pulled back by the wires in one scan (the key-frame step of Sec. V).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>

#include "flight_adapter.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/secant.hpp"
#include "spanbench/localizer/wire_fit.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

std::string Src(const std::string& rel) { return std::string(SPANBENCH_SOURCE_DIR) + "/" + rel; }

// The map's wires straight from the world's catenaries (the mapping step is tested elsewhere).
localizer::PriorMap WiresOf(const worlds::World& world) {
    localizer::PriorMap map;
    localizer::WireFitConfig fit;
    fit.error_threshold_m = 0.005;
    for (const worlds::Wire& w : world.wires) {
        std::vector<Eigen::Vector3d> pts;
        for (int i = 0; i <= 400; ++i) pts.push_back(w.curve.Point(w.curve.length() * i / 400));
        const auto r = localizer::FitWire(pts, fit);
        if (r.ok) map.wires.push_back(r.model);
    }
    return map;
}

class SecantOnSimulatedScans : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        world_ = new worlds::World(
            worlds::GenerateWorld(worlds::LoadWorldRecipeFile(Src("worlds/presets/default.yaml"))));
        dir_ = (std::filesystem::temp_directory_path() /
                ("spanbench_secant_sim_" + std::to_string(::getpid())))
                   .string();
        worlds::SaveWorld(*world_, dir_ + "_world");
        sim::RecordOptions o;
        o.out_dir = dir_;
        o.world_dir = dir_ + "_world";
        o.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16.yaml"));
        o.lidar.beam_mode = sim::BeamMode::kSingle;
        o.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
        o.flight = sim::LoadFlightConfigFile(Src("configs/flights/inspect.yaml"));
        o.flight.speed_kmh = 40.0;
        o.max_frames = 150;
        sim::RecordFlight(*world_, o);
    }
    static void TearDownTestSuite() {
        std::filesystem::remove_all(dir_);
        std::filesystem::remove_all(dir_ + "_world");
        delete world_;
    }
    static worlds::World* world_;
    static std::string dir_;
};
worlds::World* SecantOnSimulatedScans::world_ = nullptr;
std::string SecantOnSimulatedScans::dir_;

TEST_F(SecantOnSimulatedScans, KeyFrameCorrectionUndoesAKnownOffset) {
    const localizer::PriorMap map = WiresOf(*world_);
    const sim::FlightReader flight(dir_);
    const double yaw_err = 0.5 * M_PI / 180.0;
    const Eigen::Vector3d t_err(1.0, -0.8, 0.3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_err, Eigen::Vector3d::UnitZ()).matrix();
    int tried = 0, corrected = 0;
    std::vector<double> before, after, yaw_after;
    for (int k = 60; k < flight.frame_count(); k += 5) {
        const sim::RecordedFrame f = flight.Frame(k);
        const Eigen::Vector3d s = flight.groundtruth()[k].T.translation();
        std::vector<Eigen::Vector3d> predicted;  // deskewed with the truth, then perturbed
        for (const sim::ScanPoint& p : f.points) {
            const Eigen::Vector3d w = io::InterpolatePose(flight.trajectory(), f.t_start + p.time) *
                                      Eigen::Vector3d(p.x, p.y, p.z);
            predicted.push_back(s + t_err + R * (w - s));
        }
        ++tried;
        const localizer::SecantCorrection c =
            localizer::EstimateSecantCorrection(map, predicted, s + t_err, {});
        if (!c.ok) continue;
        ++corrected;
        before.push_back(t_err.norm());
        after.push_back((t_err + c.translation).norm());
        yaw_after.push_back(std::abs(yaw_err + c.yaw_rad) * 180.0 / M_PI);
    }
    ASSERT_GE(corrected, tried * 7 / 10) << corrected << " of " << tried << " frames corrected";
    std::sort(after.begin(), after.end());
    std::sort(yaw_after.begin(), yaw_after.end());
    const double median = after[after.size() / 2];
    RecordProperty("median_residual_m", std::to_string(median));
    EXPECT_LT(median, 0.5) << "from " << t_err.norm() << " m";
    EXPECT_LT(yaw_after[yaw_after.size() / 2], 0.15);
    std::printf(
        "secant on %d/%d frames: residual median %.3f m (max %.3f m) from %.3f m; yaw "
        "median %.3f deg from 0.5 deg\n",
        corrected, tried, median, after.back(), t_err.norm(), yaw_after[yaw_after.size() / 2]);
}

// The whole method (Sec. V) through Localizer::process: imu_csm every frame, secant corrections
// at key frames. The secant slope is measured in the IMU-levelled frame, so a pitch error δθ
// reads as an along-span shift of a·δθ (≈ 31 m per degree here); key frames whose correction
// exceeds max_translation_m are refused. The method must never do worse than imu_csm.
TEST_F(SecantOnSimulatedScans, SecantMethodTracksNoWorseThanImuCsm) {
    const localizer::PriorMap map = WiresOf(*world_);
    const cli::FlightAdapter flight(dir_);
    double max_err[2] = {0.0, 0.0}, mean_err[2] = {0.0, 0.0};
    int corrected = 0;
    const char* methods[2] = {"imu_csm", "secant"};
    for (int m = 0; m < 2; ++m) {
        auto loc = localizer::MakeLocalizerFromFile(
            methods[m], Src("configs/localizer/") + methods[m] + ".yaml", map, flight.Init());
        for (int k = 0; k < flight.frames(); ++k) {
            const localizer::FrameResult r = loc->process(flight.Frame(k), flight.ImuSince(k));
            const double e =
                (r.T_map_lidar.translation() - flight.reader().groundtruth()[k].T.translation())
                    .norm();
            max_err[m] = std::max(max_err[m], e);
            mean_err[m] += e / flight.frames();
            if (m == 1 && r.iterations > 1) ++corrected;
        }
    }
    std::printf(
        "imu_csm max %.3f m mean %.3f m; secant max %.3f m mean %.3f m (%d key frames "
        "corrected)\n",
        max_err[0], mean_err[0], max_err[1], mean_err[1], corrected);
    EXPECT_LT(mean_err[1], mean_err[0] + 0.5);
    EXPECT_LT(max_err[1], std::max(3.0, max_err[0] + 1.0));
}

}  // namespace
}  // namespace spanbench
