// Closed loop on simulated VLP-16 + IMU data of the default world: a short mapping pass builds
// the prior map (ground-truth poses, as `spanbench map`), then every method tracks the start of
// an inspection flight through the first tower zone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "flight_adapter.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

std::string Src(const std::string& rel) { return std::string(SPANBENCH_SOURCE_DIR) + "/" + rel; }

class LocalizerOnSimulatedFlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const worlds::World world =
            worlds::GenerateWorld(worlds::LoadWorldRecipeFile(Src("worlds/presets/default.yaml")));
        dir_ = (std::filesystem::temp_directory_path() /
                ("spanbench_localizer_loop_" + std::to_string(::getpid())))
                   .string();
        std::filesystem::remove_all(dir_);
        worlds::SaveWorld(world, dir_ + "/world");
        sim::RecordOptions o;
        o.world_dir = dir_ + "/world";
        o.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16.yaml"));
        o.lidar.beam_mode = sim::BeamMode::kSingle;
        o.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
        o.out_dir = dir_ + "/mapping";
        o.flight = sim::LoadFlightConfigFile(Src("configs/flights/mapping.yaml"));
        o.max_frames = 900;  // 90 s at 10 km/h: the first span end to end
        sim::RecordFlight(world, o);
        o.out_dir = dir_ + "/inspect";
        o.flight = sim::LoadFlightConfigFile(Src("configs/flights/inspect.yaml"));
        o.max_frames = 40;
        sim::RecordFlight(world, o);
        // The map from the mapping pass with ground-truth poses.
        const sim::FlightReader m(dir_ + "/mapping");
        std::vector<Eigen::Vector3f> pts;
        for (int k = 0; k < m.frame_count(); ++k) {
            const sim::RecordedFrame f = m.Frame(k);
            for (const sim::ScanPoint& p : f.points) {
                const Eigen::Isometry3d T = io::InterpolatePose(m.trajectory(), f.t_start + p.time);
                pts.push_back((T * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
                truth_.push_back(p.label == 4 || p.label == 5);
            }
        }
        build_ = new localizer::MapBuildResult(localizer::BuildPriorMap(pts, {}));
    }
    static void TearDownTestSuite() {
        std::filesystem::remove_all(dir_);
        delete build_;
    }
    static std::string dir_;
    static std::vector<std::uint8_t> truth_;
    static localizer::MapBuildResult* build_;
};
std::string LocalizerOnSimulatedFlight::dir_;
std::vector<std::uint8_t> LocalizerOnSimulatedFlight::truth_;
localizer::MapBuildResult* LocalizerOnSimulatedFlight::build_ = nullptr;

struct Bound {
    const char* method;
    double trans_m, rot_deg;  // largest error over the 40 frames (4 s) at the first tower
};

// One test case for all methods: the recorded flights are made once per process (ctest runs
// every test case in its own process).
TEST_F(LocalizerOnSimulatedFlight, MapAndEveryMethodInTheTowerZone) {
    const localizer::SeparationScore s = localizer::ScoreSeparation(build_->is_wire, truth_);
    std::printf("separation on %zu points: precision %.3f recall %.3f; %zu wires\n", truth_.size(),
                s.precision, s.recall, build_->map.wires.size());
    EXPECT_GE(s.precision, 0.95);
    EXPECT_GE(s.recall, 0.95);  // single-beam rays; with beam divergence 0.92 (README)
    ASSERT_FALSE(build_->map.wires.empty());
    for (const auto& w : build_->map.wires) EXPECT_LE(w.bytes(), 120);

    // Measured 2.4 m / 6.5 deg, 0.9 / 0.33, 0.18 / 0.37, 0.5 / 0.87.
    const Bound bounds[] = {
        {"csm", 4.0, 10.0}, {"imu_csm", 1.5, 0.6}, {"ndt", 0.4, 0.7}, {"gicp", 0.8, 1.5}};
    const cli::FlightAdapter flight(dir_ + "/inspect");
    for (const Bound& b : bounds) {
        auto loc = localizer::MakeLocalizer(b.method, YAML::Node(), "<defaults>", build_->map,
                                            flight.Init());
        double max_t = 0.0, max_r = 0.0;
        for (int k = 0; k < flight.frames(); ++k) {
            const localizer::FrameResult r = loc->process(flight.Frame(k), flight.ImuSince(k));
            const Eigen::Isometry3d& gt = flight.reader().groundtruth()[k].T;
            max_t = std::max(max_t, (r.T_map_lidar.translation() - gt.translation()).norm());
            max_r = std::max(
                max_r,
                Eigen::AngleAxisd(r.T_map_lidar.rotation().transpose() * gt.rotation()).angle() *
                    180.0 / M_PI);
        }
        std::printf("%s: max translation error %.3f m, max rotation error %.3f deg\n", b.method,
                    max_t, max_r);
        EXPECT_LT(max_t, b.trans_m) << b.method;
        EXPECT_LT(max_r, b.rot_deg) << b.method;
    }
}

}  // namespace
}  // namespace spanbench
