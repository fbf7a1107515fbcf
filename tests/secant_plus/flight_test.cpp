// secant_plus in the closed loop on a simulated flight of the default world: a mapping pass
// builds the prior map (no map noise), then an inspection pass at 30 km/h (300 frames,
// single-ray VLP-16) is localized by secant_plus, imu_csm and gicp; secant_plus's position
// covariance is checked against its errors (NEES).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

using fixtures::Src;

class SecantPlusOnSimulatedFlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        world_ = new worlds::World(fixtures::DefaultWorld());
        map_ = new loop::MapResult(fixtures::NoiseFreeMap(*world_));
        // 30 s: the first tower zone and 250 m into the span.
        sim::FlightSetup s = fixtures::SingleRayFlight("inspect", 300);
        s.flight.speed_kmh = 30.0;
        sim::SimulatedFlight inspection(*world_, s);
        flight_ = new sim::FrameList(inspection);
    }
    static void TearDownTestSuite() {
        delete flight_;
        delete map_;
        delete world_;
    }
    static worlds::World* world_;
    static loop::MapResult* map_;
    static sim::FrameList* flight_;
};
worlds::World* SecantPlusOnSimulatedFlight::world_ = nullptr;
loop::MapResult* SecantPlusOnSimulatedFlight::map_ = nullptr;
sim::FrameList* SecantPlusOnSimulatedFlight::flight_ = nullptr;

// secant_plus frame by frame, keeping the covariances; the run as loop::Localize makes it.
struct CovarianceRun {
    loop::MethodRun run;
    std::vector<localizer::FrameResult> results;
};
CovarianceRun RunSecantPlus(const sim::FrameList& flight, const localizer::PriorMap& map) {
    const sim::FlightRecord& record = flight.record();
    auto config =
        std::get<localizer::SecantPlusLocalizerConfig>(localizer::DefaultConfig("secant_plus"));
    config.map_error = {0.0, 0.0};  // the map is noise-free: no survey error to report
    auto loc = localizer::MakeLocalizer(config, map, loop::LocalizerInitOf(record));
    CovarianceRun out;
    out.run.name = "secant_plus";
    for (const sim::RecordedFrame& f : flight.frames()) {
        const localizer::FrameResult r =
            loc->process(loop::ToLidarFrame(f), loop::ImuSince(record, f.index));
        out.run.estimate.push_back({f.t_start, r.T_map_lidar});
        out.run.log.push_back({f.index, f.t_start, r.wall_ms, r.status, r.score, r.iterations});
        out.run.lost_frames += r.status == localizer::Status::kLost;
        out.run.degraded_frames += r.status == localizer::Status::kDegraded;
        out.results.push_back(r);
    }
    return out;
}

TEST_F(SecantPlusOnSimulatedFlight, ConsistentAndBetterThanImuCsmInTheSpan) {
    const CovarianceRun sp = RunSecantPlus(*flight_, map_->map);
    const std::vector<io::StampedPose>& gt = flight_->record().groundtruth;
    ASSERT_EQ(sp.results.size(), gt.size());

    // Position NEES: e^T Sigma_p^-1 e, averaged over the frames (3 dof: 1 is consistent).
    double nees = 0.0;
    for (std::size_t k = 0; k < gt.size(); ++k) {
        const Eigen::Vector3d e = sp.results[k].T_map_lidar.translation() - gt[k].T.translation();
        const Eigen::Matrix3d S = sp.results[k].covariance.topLeftCorner<3, 3>();
        nees += e.dot(S.ldlt().solve(e)) / 3.0;
    }
    nees /= double(gt.size());

    flight_->Rewind();
    std::vector<loop::MethodSpec> methods;
    for (const char* m : {"imu_csm", "gicp"}) {
        methods.push_back({m, Src("configs/localizer/") + m + ".yaml"});
    }
    const std::vector<loop::MethodRun> runs = loop::Localize(*flight_, methods, map_->map);
    const loop::MethodResult plus = loop::ScoreRun(sp.run, gt, *world_);
    const loop::MethodResult imu_csm = loop::ScoreRun(runs[0], gt, *world_);
    const loop::MethodResult gicp = loop::ScoreRun(runs[1], gt, *world_);
    for (const loop::MethodResult* m : {&plus, &imu_csm, &gicp}) {
        const loop::FrameTiming t = loop::TimingOf(m->frame_ms);
        std::printf(
            "%-12s span ATE mean %.3f rms %.3f max %.3f m, along-span rms %.3f m, span ARE mean "
            "%.3f deg; all ATE mean %.3f m; frame %.1f / p95 %.1f ms; degraded %d lost %d\n",
            m->name.c_str(), m->score.ate_span.mean, m->score.ate_span.rmse, m->score.ate_span.max,
            m->score.along_span.rmse, m->score.are_span.mean, m->score.ate_all.mean, t.mean, t.p95,
            m->degraded_frames, m->lost_frames);
    }
    std::printf("secant_plus position NEES (per dof) %.3f over %zu frames\n", nees, gt.size());
    ASSERT_GT(plus.score.ate_span.count, 0) << "the flight must reach the span";
    // Measured 0.19: conservative, as it should be here, since the filter carries the realistic
    // map's consider errors (0.15 m per wire, 3 cm per cloud group) on a noise-free map.
    EXPECT_GE(nees, 0.1);
    EXPECT_LE(nees, 3.0);
    // Measured: span ATE mean 0.035 m, rms 0.038 m, max 0.066 m; span ARE mean 0.028 deg.
    EXPECT_LT(plus.score.ate_span.mean, 0.10);
    EXPECT_LT(plus.score.ate_span.rmse, 0.12);
    EXPECT_LT(plus.score.ate_span.max, 0.30);
    EXPECT_LT(plus.score.are_span.mean, 0.10);
    EXPECT_LT(plus.score.ate_span.mean, imu_csm.score.ate_span.mean);
    EXPECT_LT(plus.score.ate_span.mean, gicp.score.ate_span.mean);
    EXPECT_EQ(plus.lost_frames, 0);
}

}  // namespace
}  // namespace spanbench
