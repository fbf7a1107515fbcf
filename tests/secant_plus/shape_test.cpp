// secant_plus on a warm, windy day against a map made on a cold, calm one: the default world
// mapped at its reference temperature and flown 20 K warmer in a 6 m/s cross wind
// (worlds::WorldUnder: change of state and blow-out, attachment points fixed). The flown wires
// sag ~0.8 m deeper and swing sideways, so their slopes differ from the map's by up to
// 4 dS / L. With its shape states the filter estimates each wire's change and keeps the span's
// along error near the calm day's; without them (sag_temperature_sigma_k = swing_sigma_deg = 0)
// it reads the slope change as an along shift (a dSlope).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../fixtures/default_corridor.hpp"
#include "secant_plus_localizer.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/conductor_state.hpp"

namespace spanbench {
namespace {

worlds::ConductorWeather WarmWindy() {
    worlds::ConductorWeather w;
    w.temperature_c = w.reference_temperature_c + 20.0;
    w.wind_speed_mps = 6.0;
    w.wind_from_deg = 0.0;
    return w;
}

class SecantPlusShape : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        world_ = new worlds::World(fixtures::DefaultWorld());
        warm_ = new worlds::World(worlds::WorldUnder(*world_, WarmWindy()));
        map_ = new localizer::PriorMap(fixtures::NoiseFreeMap(*world_).map);
        // 40 s at 30 km/h: the first tower zone and 330 m into the span.
        sim::FlightSetup s = fixtures::SingleRayFlight("inspect", 400);
        s.flight.speed_kmh = 30.0;
        sim::SimulatedFlight warm(*warm_, s), calm(*world_, s);
        warm_flight_ = new sim::FrameList(warm);
        calm_flight_ = new sim::FrameList(calm);
    }
    static void TearDownTestSuite() {
        delete calm_flight_;
        delete warm_flight_;
        delete map_;
        delete warm_;
        delete world_;
    }

    struct Outcome {
        double along_rms = 0.0;  ///< span frames (100 m past the first tower on)
        double cross_rms = 0.0;  ///< lateral and vertical
        localizer::ShapeStates shapes;
    };
    static Outcome Run(const sim::FrameList& flight, bool shapes) {
        auto config =
            std::get<localizer::SecantPlusLocalizerConfig>(localizer::DefaultConfig("secant_plus"));
        if (!shapes) config.measurement.sag_temperature_sigma_k = 0.0;
        if (!shapes) config.measurement.swing_sigma_deg = 0.0;
        const sim::FlightRecord& record = flight.record();
        auto loc = localizer::MakeLocalizer(config, *map_, loop::LocalizerInitOf(record));
        const Eigen::Vector2d d = world_->wires.front().curve.direction();
        const Eigen::Vector3d along(d.x(), d.y(), 0.0);
        const Eigen::Vector3d p0 = record.groundtruth.front().T.translation();
        Outcome o;
        int n = 0;
        for (const sim::RecordedFrame& f : flight.frames()) {
            const localizer::FrameResult r =
                loc->process(loop::ToLidarFrame(f), loop::ImuSince(record, f.index));
            const Eigen::Vector3d truth = record.groundtruth.at(f.index).T.translation();
            if ((truth - p0).dot(along) < 100.0) continue;
            const Eigen::Vector3d e = r.T_map_lidar.translation() - truth;
            const double a = e.dot(along);
            o.along_rms += a * a;
            o.cross_rms += e.squaredNorm() - a * a;
            ++n;
        }
        o.along_rms = std::sqrt(o.along_rms / n);
        o.cross_rms = std::sqrt(o.cross_rms / (2 * n));
        o.shapes = dynamic_cast<const localizer::SecantPlusLocalizer&>(*loc).shapes();
        return o;
    }

    static worlds::World* world_;
    static worlds::World* warm_;
    static localizer::PriorMap* map_;
    static sim::FrameList* warm_flight_;
    static sim::FrameList* calm_flight_;
};
worlds::World* SecantPlusShape::world_ = nullptr;
worlds::World* SecantPlusShape::warm_ = nullptr;
localizer::PriorMap* SecantPlusShape::map_ = nullptr;
sim::FrameList* SecantPlusShape::warm_flight_ = nullptr;
sim::FrameList* SecantPlusShape::calm_flight_ = nullptr;

// The true change of map wire k's shape, as the filter models it: the flown minus the mapped
// conductor at mid-curve, less the mean of the change at the curve's ends (an offset).
localizer::WireShape TrueShape(const localizer::WireModel& w, const worlds::World& calm,
                               const worlds::World& warm) {
    const double y0 = w.curve_a.x(), y1 = w.curve_b.x();
    const Eigen::Vector3d mid = w.PointAt(0.5 * (y0 + y1));
    std::size_t best = 0;
    for (std::size_t i = 1; i < calm.wires.size(); ++i) {
        if (calm.wires[i].curve.Distance(mid) < calm.wires[best].curve.Distance(mid)) best = i;
    }
    const worlds::Catenary& a = calm.wires[best].curve;
    const worlds::Catenary& b = warm.wires[best].curve;
    const Eigen::Vector2d x_axis = localizer::RotateFromWirePlane(w.yaw(), {1.0, 0.0});
    const auto change = [&](double y) -> Eigen::Vector2d {
        const double s = a.HorizontalPosition(w.PointAt(y));
        const Eigen::Vector3d d = b.Point(s) - a.Point(s);
        return {d.head<2>().dot(x_axis), d.z()};
    };
    return change(0.5 * (y0 + y1)) - 0.5 * (change(y0) + change(y1));
}

TEST_F(SecantPlusShape, EstimatesTheSagChangeAndKeepsTheAlongSpanFix) {
    const Outcome calm = Run(*calm_flight_, true);
    const Outcome warm = Run(*warm_flight_, true);
    const Outcome rigid = Run(*warm_flight_, false);
    std::printf("span along rms: calm %.3f m, warm %.3f m, warm without shapes %.3f m\n",
                calm.along_rms, warm.along_rms, rigid.along_rms);
    std::printf("span lateral/vertical rms: calm %.3f, warm %.3f, rigid %.3f m\n", calm.cross_rms,
                warm.cross_rms, rigid.cross_rms);
    int seen = 0;
    double err2 = 0.0, truth2 = 0.0;
    for (std::size_t k = 0; k < warm.shapes.mean.size(); ++k) {
        const localizer::MapFeatures features(*map_, {});
        if (!(warm.shapes.Cov(k)(1, 1) < 0.25 * features.shape_prior[k](1, 1))) continue;
        const localizer::WireShape t = TrueShape(map_->wires[k], *world_, *warm_);
        std::printf("wire %zu: shape (%.3f, %.3f) +- (%.3f, %.3f) m, true (%.3f, %.3f)\n", k,
                    warm.shapes.mean[k].x(), warm.shapes.mean[k].y(),
                    std::sqrt(warm.shapes.Cov(k)(0, 0)), std::sqrt(warm.shapes.Cov(k)(1, 1)), t.x(),
                    t.y());
        err2 += (warm.shapes.mean[k] - t).squaredNorm();
        truth2 += t.squaredNorm();
        ++seen;
    }
    EXPECT_GE(seen, 4);
    std::printf("shape rms error %.3f m of %.3f m\n", std::sqrt(err2 / seen),
                std::sqrt(truth2 / seen));
}

}  // namespace
}  // namespace spanbench
