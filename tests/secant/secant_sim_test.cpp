// Secant-slope correction on simulated VLP-16 scans of the default world: a pose perturbed by a
// known offset is pulled back by the wires in one scan (the key-frame step of Sec. V).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/secant.hpp"
#include "spanbench/localizer/wire_fit.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

using fixtures::Src;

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
        world_ = new worlds::World(fixtures::DefaultWorld());
        // 30 s: through the first tower zone, 250 m into the span.
        sim::FlightSetup s = fixtures::SingleRayFlight("inspect", 300);
        s.flight.speed_kmh = 30.0;
        sim::SimulatedFlight flight(*world_, s);
        flight_ = new sim::FrameList(flight);
    }
    static void TearDownTestSuite() {
        delete flight_;
        delete world_;
    }
    static worlds::World* world_;
    static sim::FrameList* flight_;
};
worlds::World* SecantOnSimulatedScans::world_ = nullptr;
sim::FrameList* SecantOnSimulatedScans::flight_ = nullptr;

TEST_F(SecantOnSimulatedScans, KeyFrameCorrectionUndoesAKnownOffset) {
    const localizer::PriorMap map = WiresOf(*world_);
    const sim::FrameList& flight = *flight_;
    const sim::FlightRecord& record = flight.record();
    const double yaw_err = 0.5 * M_PI / 180.0;
    const Eigen::Vector3d t_err(1.0, -0.8, 0.3);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_err, Eigen::Vector3d::UnitZ()).matrix();
    int tried = 0, corrected = 0;
    std::vector<double> before, after, yaw_after;
    for (int k = 60; k < flight.frame_count(); k += 5) {
        const sim::RecordedFrame& f = flight.frames()[k];
        const Eigen::Vector3d s = record.groundtruth[k].T.translation();
        std::vector<Eigen::Vector3d> predicted;  // deskewed with the truth, then perturbed
        for (const Eigen::Vector3d& w : sim::ScanInWorld(f, record.trajectory)) {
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
// reads as an along-span shift of a·δθ (≈ 26 m per degree here); an axis whose correction
// exceeds its gate (max_along_m, max_lateral_m, max_vertical_m) is left out. The map here has
// no tower points, so no key frame waits for a tower. At least one correction must be
// accepted, and the span error must be no worse than imu_csm's.
TEST_F(SecantOnSimulatedScans, SecantMethodCorrectsAndIsNoWorseThanImuCsmInTheSpan) {
    const localizer::PriorMap map = WiresOf(*world_);
    std::vector<loop::MethodSpec> methods;
    for (const char* m : {"imu_csm", "secant"}) {
        methods.push_back({m, Src("configs/localizer/") + m + ".yaml"});
    }
    flight_->Rewind();
    const std::vector<loop::MethodRun> runs = loop::Localize(*flight_, methods, map);
    const std::vector<io::StampedPose>& gt = flight_->record().groundtruth;
    const loop::MethodResult imu_csm = loop::ScoreRun(runs[0], gt, *world_);
    const loop::MethodResult secant = loop::ScoreRun(runs[1], gt, *world_);
    int corrected = 0;
    for (const loop::FrameLog& f : runs[1].log) corrected += f.iterations > 1;
    std::printf(
        "imu_csm span mean %.3f m (max %.3f); secant span mean %.3f m (max %.3f); %d key frames "
        "corrected\n",
        imu_csm.score.ate_span.mean, imu_csm.score.ate_span.max, secant.score.ate_span.mean,
        secant.score.ate_span.max, corrected);
    ASSERT_GT(imu_csm.score.ate_span.count, 0) << "the flight must reach the span";
    EXPECT_GE(corrected, 1);
    EXPECT_LE(secant.score.ate_span.mean, imu_csm.score.ate_span.mean);
}

}  // namespace
}  // namespace spanbench
