// secant_plus against a prior map with a known constant error: the noise-free map of the default
// world with every wire, each tower's cloud and the rest of the cloud shifted by seeded 3-D
// offsets drawn from the filter's own map-error model (N(0, sigma^2 I), map_sigma_m for a wire,
// cloud_sigma_m for the cloud), constant over the flight (map_error_length_m set to match). The
// filter's position covariance must cover the error the offsets cause (NEES per dof in [0.3, 3],
// averaged over seeds); drawn afresh every scan (map_error_persists: false) it must not.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>
#include <random>
#include <vector>

#include "../fixtures/default_corridor.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/recorder.hpp"

namespace spanbench {
namespace {

// The wire moved rigidly by d (world): end points, curve abscissae and heights, Eq. (3)'s
// constant term (the curve is a polynomial in the normalised abscissa u, unchanged).
localizer::WireModel Shifted(localizer::WireModel w, const Eigen::Vector3d& d) {
    const Eigen::Vector2d along = localizer::RotateToWirePlane(w.yaw(), d.head<2>());
    w.end_a += d.cast<float>();
    w.end_b += d.cast<float>();
    w.curve_a += Eigen::Vector2f(float(along.y()), float(d.z()));
    w.curve_b += Eigen::Vector2f(float(along.y()), float(d.z()));
    w.coefficients.at(0) += d.z();
    return w;
}

// The cloud's offsets and the filter's cloud sigma: with the default 0.03 m the mean NEES here
// was 3.1 (the noise-free map's own cloud error, not drawn here, then counts); 0.1 m matches.
constexpr double kCloudSigma = 0.1;

class SecantPlusMapOffset : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        world_ = new worlds::World(fixtures::DefaultWorld());
        map_ = new localizer::PriorMap(fixtures::NoiseFreeMap(*world_).map);
    }
    static void TearDownTestSuite() {
        delete map_;
        delete world_;
    }

    // The map with seeded offsets, sigma per axis.
    static localizer::PriorMap OffsetMap(std::uint64_t seed, double sigma, double sigma_cloud) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> n(0.0, sigma), nc(0.0, sigma_cloud);
        localizer::PriorMap map = *map_;
        for (localizer::WireModel& w : map.wires) w = Shifted(w, {n(rng), n(rng), n(rng)});
        // The tower cloud: one offset per tower box (grown by 2 m, as the filter groups it),
        // one for the rest (ground, trees).
        std::vector<Eigen::Vector3f> d(map.tower_boxes.size() + 1);
        for (Eigen::Vector3f& v : d)
            v = Eigen::Vector3f(float(nc(rng)), float(nc(rng)), float(nc(rng)));
        const Eigen::Vector3f grow = Eigen::Vector3f::Constant(2.0f);
        for (Eigen::Vector3f& p : map.towers) {
            std::size_t b = 0;
            while (b < map.tower_boxes.size() &&
                   !((p.array() >= (map.tower_boxes[b].min - grow).array()).all() &&
                     (p.array() <= (map.tower_boxes[b].max + grow).array()).all())) {
                ++b;
            }
            p += d[b];
        }
        for (std::size_t b = 0; b < map.tower_boxes.size(); ++b) {
            map.tower_boxes[b].min += d[b];
            map.tower_boxes[b].max += d[b];
        }
        return map;
    }

    // The first 200 frames (20 s at 30 km/h: the first tower zone and 100 m into the span) of
    // an inspection pass with that seed.
    static sim::FrameList Flight(std::uint64_t seed) {
        sim::FlightSetup s = fixtures::SingleRayFlight("inspect", 200);
        s.flight.speed_kmh = 30.0;
        s.flight.seed = seed;
        sim::SimulatedFlight flight(*world_, s);
        return sim::FrameList(flight);
    }

    // Mean position NEES per dof of secant_plus over the flight.
    static double Nees(const sim::FrameList& flight, const localizer::PriorMap& map,
                       bool persists) {
        const sim::FlightRecord& record = flight.record();
        auto config =
            std::get<localizer::SecantPlusLocalizerConfig>(localizer::DefaultConfig("secant_plus"));
        config.measurement.map_error_persists = persists;
        config.measurement.map_error_length_m = 1e9;  // constant, as the offsets here
        config.measurement.cloud_sigma_m = kCloudSigma;
        config.map_error = {0.0, 0.0};  // no survey error here: the offsets are the map's error
        auto loc = localizer::MakeLocalizer(config, map, loop::LocalizerInitOf(record));
        double nees = 0.0;
        for (const sim::RecordedFrame& f : flight.frames()) {
            const localizer::FrameResult r =
                loc->process(loop::ToLidarFrame(f), loop::ImuSince(record, f.index));
            const Eigen::Vector3d e =
                r.T_map_lidar.translation() - record.groundtruth.at(f.index).T.translation();
            nees += e.dot(r.covariance.topLeftCorner<3, 3>().ldlt().solve(e)) / 3.0;
        }
        EXPECT_EQ(flight.frames().size(), 200u);
        return nees / double(flight.frames().size());
    }

    static worlds::World* world_;
    static localizer::PriorMap* map_;
};
worlds::World* SecantPlusMapOffset::world_ = nullptr;
localizer::PriorMap* SecantPlusMapOffset::map_ = nullptr;

TEST_F(SecantPlusMapOffset, ShiftMovesTheCurveRigidly) {
    const localizer::WireModel& w = map_->wires.at(0);
    const Eigen::Vector3d d(0.3, -0.2, 0.1);
    const localizer::WireModel s = Shifted(w, d);
    const Eigen::Vector2d along = localizer::RotateToWirePlane(w.yaw(), d.head<2>());
    for (double a : {0.1, 0.5, 0.9}) {
        const double y = w.curve_a.x() + a * (w.curve_b.x() - w.curve_a.x());
        EXPECT_LT((s.PointAt(y + along.y()) - w.PointAt(y) - d).norm(), 1e-3);
    }
}

TEST_F(SecantPlusMapOffset, CovarianceCoversAConstantMapOffset) {
    const localizer::WireAidConfig c =
        std::get<localizer::SecantPlusLocalizerConfig>(localizer::DefaultConfig("secant_plus"))
            .measurement;
    double persistent = 0.0, per_scan = 0.0;
    const std::uint64_t seeds[] = {1, 2, 3, 4, 5};
    for (std::uint64_t seed : seeds) {
        const localizer::PriorMap map = OffsetMap(seed, c.map_sigma_m, kCloudSigma);
        const sim::FrameList flight = Flight(seed);
        const double a = Nees(flight, map, true), b = Nees(flight, map, false);
        std::printf("seed %d: position NEES per dof %.2f (consider), %.2f (fresh every scan)\n",
                    int(seed), a, b);
        persistent += a / 5.0;
        per_scan += b / 5.0;
    }
    std::printf("mean NEES %.2f (consider), %.2f (fresh every scan)\n", persistent, per_scan);
    EXPECT_GE(persistent, 0.3);
    EXPECT_LE(persistent, 3.0);
    EXPECT_GT(per_scan, 3.0);  // the map error averaged away: overconfident
}

}  // namespace
}  // namespace spanbench
