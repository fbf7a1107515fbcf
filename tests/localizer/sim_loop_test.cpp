// Closed loop on simulated VLP-16 + IMU data of the default world: a short mapping pass builds
// the prior map (ground-truth poses, as `spanbench map`), then every method tracks the start of
// an inspection flight through the first tower zone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

using fixtures::Src;

// Everything in memory: the map from a mapping pass with ground-truth poses (no map noise),
// then the inspection frames.
class LocalizerOnSimulatedFlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const worlds::World world = fixtures::DefaultWorld();
        map_ = new loop::MapResult(fixtures::NoiseFreeMap(world));
        sim::SimulatedFlight inspection(world, fixtures::SingleRayFlight("inspect", 40));
        inspection_ = new sim::FrameList(inspection);
    }
    static void TearDownTestSuite() {
        delete map_;
        delete inspection_;
    }
    static loop::MapResult* map_;
    static sim::FrameList* inspection_;
};
loop::MapResult* LocalizerOnSimulatedFlight::map_ = nullptr;
sim::FrameList* LocalizerOnSimulatedFlight::inspection_ = nullptr;

struct Bound {
    const char* method;
    double trans_m, rot_deg;  // largest error over the 40 frames (4 s) at the first tower
};

// One test case for all methods: the recorded flights are made once per process (ctest runs
// every test case in its own process).
TEST_F(LocalizerOnSimulatedFlight, MapAndEveryMethodInTheTowerZone) {
    const loop::MapStats& s = map_->stats;
    std::printf("separation on %zu points: precision %.3f recall %.3f; %zu wires\n", s.points,
                s.separation.precision, s.separation.recall, s.wires);
    EXPECT_GE(s.separation.precision, 0.95);
    EXPECT_GE(s.separation.recall, 0.95);  // single-beam rays; with beam divergence 0.92 (README)
    ASSERT_FALSE(map_->map.wires.empty());
    for (const auto& w : map_->map.wires) EXPECT_LE(w.bytes(), 120);

    // Measured 2.4 m / 6.5 deg, 0.9 / 0.33, 0.18 / 0.37, 0.5 / 0.87.
    const Bound bounds[] = {
        {"csm", 4.0, 10.0}, {"imu_csm", 1.5, 0.6}, {"ndt", 0.4, 0.7}, {"gicp", 0.8, 1.5}};
    std::vector<loop::MethodSpec> methods;
    for (const Bound& b : bounds) {
        methods.push_back({b.method, Src("configs/localizer/") + b.method + ".yaml"});
    }
    inspection_->Rewind();
    const std::vector<loop::MethodRun> runs = loop::Localize(*inspection_, methods, map_->map);
    const std::vector<io::StampedPose>& gt = inspection_->record().groundtruth;
    for (std::size_t m = 0; m < runs.size(); ++m) {
        double max_t = 0.0, max_r = 0.0;
        for (std::size_t k = 0; k < gt.size(); ++k) {
            const Eigen::Isometry3d& e = runs[m].estimate[k].T;
            max_t = std::max(max_t, (e.translation() - gt[k].T.translation()).norm());
            max_r = std::max(
                max_r, Eigen::AngleAxisd(e.rotation().transpose() * gt[k].T.rotation()).angle() *
                           180.0 / M_PI);
        }
        const Bound& b = bounds[m];
        std::printf("%s: max translation error %.3f m, max rotation error %.3f deg\n", b.method,
                    max_t, max_r);
        EXPECT_LT(max_t, b.trans_m) << b.method;
        EXPECT_LT(max_r, b.rot_deg) << b.method;
    }
}

}  // namespace
}  // namespace spanbench
