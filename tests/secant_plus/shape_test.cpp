// secant_plus on a warm, windy day against a map made on a cold, calm one: the default world
// mapped at its reference temperature and flown 20 K warmer in a 6 m/s cross wind
// (worlds::WorldUnder: change of state and blow-out, attachment points fixed). The flown wires
// sag ~0.8 m deeper and swing sideways, so their slopes differ from the map's by up to
// 4 dS / L. With its shape states the filter estimates each wire's change and keeps the span's
// along error near the calm day's; without them (sag_temperature_sigma_k = swing_sigma_deg = 0)
// it reads the slope change as an along shift (a dSlope) and the swing as a lateral offset;
// considered (the default, not estimated) they keep it consistent and the cross-wire error low.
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
        // A mapping pass over the whole first span (its far tower too: where the wires hang).
        sim::SimulatedFlight mapping(*world_, fixtures::SingleRayFlight("mapping", 1500));
        loop::MapOptions o;
        o.noise.model = loop::MapNoiseModel::kIid;
        o.noise.frame_sigma_m = o.noise.frame_sigma_deg = 0.0;
        map_ = new localizer::PriorMap(loop::BuildMap(mapping, world_, o).map);
        // 44 s at 30 km/h: the first tower zone, the span and the second tower.
        sim::FlightSetup s = fixtures::SingleRayFlight("inspect", 440);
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
        double along_rms = 0.0;   ///< span frames (100 m past the first tower on)
        double cross_rms = 0.0;   ///< lateral and vertical
        double along_nees = 0.0;  ///< mean along-span e^2 / sigma^2
        localizer::ShapeStates shapes;
    };
    enum class Shapes { kRigid, kEstimated, kConsidered };
    static Outcome Run(const sim::FrameList& flight, Shapes mode) {
        auto config =
            std::get<localizer::SecantPlusLocalizerConfig>(localizer::DefaultConfig("secant_plus"));
        config.map_error = {0.0, 0.0};  // the map is noise-free: no survey error to report
        const bool shapes = mode != Shapes::kRigid;
        config.measurement.sag_temperature_sigma_k = shapes ? 15.0 : 0.0;  // the physical prior
        config.measurement.swing_sigma_deg = shapes ? 5.0 : 0.0;
        config.measurement.consider_shapes = mode == Shapes::kConsidered;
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
            o.along_nees += a * a / along.dot(r.covariance.topLeftCorner<3, 3>() * along);
            ++n;
        }
        o.along_rms = std::sqrt(o.along_rms / n);
        o.cross_rms = std::sqrt(o.cross_rms / (2 * n));
        o.along_nees /= n;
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
// conductor at mid-span between the wire's attachments (where the change vanishes).
localizer::WireShape TrueShape(const localizer::WireCurve& w, const localizer::WireModel& model,
                               const worlds::World& calm, const worlds::World& warm) {
    const Eigen::Vector3d mid = model.PointAt(0.5 * (model.curve_a.x() + model.curve_b.x()));
    std::size_t best = 0;
    for (std::size_t i = 1; i < calm.wires.size(); ++i) {
        if (calm.wires[i].curve.Distance(mid) < calm.wires[best].curve.Distance(mid)) best = i;
    }
    const worlds::Catenary& a = calm.wires[best].curve;
    const worlds::Catenary& b = warm.wires[best].curve;
    const Eigen::Vector2d x_axis = localizer::RotateFromWirePlane(w.yaw(), {1.0, 0.0});
    const double s =
        a.HorizontalPosition(model.PointAt(0.5 * (w.attachment_a() + w.attachment_b())));
    const Eigen::Vector3d d = b.Point(s) - a.Point(s);
    return {d.head<2>().dot(x_axis), d.z()};
}

TEST_F(SecantPlusShape, EstimatesTheSagChangeAndSwingAndKeepsTheAlongSpanFix) {
    const Outcome calm = Run(*calm_flight_, Shapes::kEstimated);
    const Outcome warm = Run(*warm_flight_, Shapes::kEstimated);
    const Outcome rigid = Run(*warm_flight_, Shapes::kRigid);
    std::printf("span along rms: calm %.3f m, warm %.3f m, warm without shapes %.3f m\n",
                calm.along_rms, warm.along_rms, rigid.along_rms);
    std::printf("span lateral/vertical rms: calm %.3f, warm %.3f, rigid %.3f m\n", calm.cross_rms,
                warm.cross_rms, rigid.cross_rms);
    std::printf("along NEES: calm %.2f, warm %.2f, rigid %.2f\n", calm.along_nees, warm.along_nees,
                rigid.along_nees);
    // Measured: along 0.127 m against 4.57 m rigid (the ground gives the height only, so the
    // moved wires alone hold the rigid filter), along NEES 1.20; lateral/vertical 0.019 against
    // 0.311 m.
    EXPECT_LT(warm.along_rms, rigid.along_rms);
    EXPECT_LT(warm.along_rms, 0.2);
    EXPECT_GT(warm.along_nees, 0.3);
    EXPECT_LT(warm.along_nees, 3.0);
    EXPECT_LT(warm.cross_rms, 0.5 * rigid.cross_rms);
    // The shapes of the first span's wires (hung at both of its towers) against the truth.
    localizer::WireAidConfig with_shapes;
    with_shapes.sag_temperature_sigma_k = 15.0;
    with_shapes.swing_sigma_deg = 5.0;
    const localizer::MapFeatures features(*map_, with_shapes);  // with the attachments
    ASSERT_EQ(features.wires.size(), map_->wires.size());
    int seen = 0;
    Eigen::Vector2d err2 = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < warm.shapes.mean.size(); ++k) {
        const localizer::WireCurve& w = features.wires[k];
        if (!(w.attachment_a() < 50.0 && w.attachment_b() > 330.0 && w.attachment_b() < 400.0)) {
            continue;
        }
        const localizer::WireShape t = TrueShape(w, map_->wires[k], *world_, *warm_);
        std::printf("wire %zu: shape (%.3f, %.3f) +- (%.3f, %.3f) m, true (%.3f, %.3f)\n", k,
                    warm.shapes.mean[k].x(), warm.shapes.mean[k].y(),
                    std::sqrt(warm.shapes.Cov(k)(0, 0)), std::sqrt(warm.shapes.Cov(k)(1, 1)), t.x(),
                    t.y());
        err2 += (warm.shapes.mean[k] - t).cwiseAbs2();
        ++seen;
    }
    ASSERT_GE(seen, 6);
    const Eigen::Vector2d rms = (err2 / seen).cwiseSqrt();
    std::printf("shape rms error: lateral %.3f m, vertical %.3f m over %d wires\n", rms.x(),
                rms.y(), seen);
    EXPECT_LT(rms.y(), 0.1);  // of a 0.72 m sag change
    EXPECT_LT(rms.x(), 0.4);  // of a 0.56 m swing (0.30 m: a bundle's sub-conductors trade it)
}

// Considered (the default), the shapes are not estimated: the filter only knows each wire's
// slope may have changed, so the warm day's along error stays inside its covariance.
TEST_F(SecantPlusShape, ConsideredShapesKeepTheWarmDayConsistent) {
    const Outcome rigid = Run(*warm_flight_, Shapes::kRigid);
    const Outcome considered = Run(*warm_flight_, Shapes::kConsidered);
    std::printf(
        "warm day, considered shapes: along rms %.3f m (rigid %.3f), NEES %.2f (%.2f), "
        "lateral/vertical %.3f m (%.3f)\n",
        considered.along_rms, rigid.along_rms, considered.along_nees, rigid.along_nees,
        considered.cross_rms, rigid.cross_rms);
    // Measured: along 0.070 m (rigid 4.57), NEES 0.18 (4858), lateral/vertical 0.235 m
    // (0.311): the swing's sigma widens the cross-wire gates the rigid filter closes too soon.
    // The ground outside the towers gives the height only, so nothing but the (moved) wires
    // holds the rigid filter horizontally; considered, the filter stays conservative (it also
    // carries the realistic map's consider errors on this noise-free map).
    EXPECT_LT(considered.along_rms, 0.1 * rigid.along_rms);
    EXPECT_GT(considered.along_nees, 0.1);
    EXPECT_LT(considered.along_nees, 3.0);
    EXPECT_LT(considered.cross_rms, 0.85 * rigid.cross_rms);
    for (const localizer::WireShape& m : considered.shapes.mean)
        EXPECT_EQ(m, localizer::WireShape::Zero());
}

}  // namespace
}  // namespace spanbench
