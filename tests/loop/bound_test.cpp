// The physical-limit recursion on an analytic case: a straight, level wire and no tower. The
// wire fixes lateral and vertical position (and tilt), not the position along it, whose
// variance grows as the IMU's double integration σ_p0² + σ_v0² t² + σ_a² t³/3; one tower face
// across the line resets it.
#include "spanbench/loop/bound.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spanbench::loop {
namespace {

constexpr double kSpeed = 10.0, kG = 9.80665;

sim::FlightRecord LevelFlight(double duration_s) {
    sim::FlightRecord r;
    r.scan_period_s = 0.1;
    for (int i = 0; i * 0.005 <= duration_s + 1e-9; ++i) {
        const double t = i * 0.005;
        io::StampedPose p;
        p.t = t;
        p.T.translation() = Eigen::Vector3d(kSpeed * t, -15.0, 15.0);
        r.trajectory.push_back(p);
        r.imu.push_back({t, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG)});
        if (i % 20 == 0) r.groundtruth.push_back(p);
    }
    r.frames = static_cast<int>(r.groundtruth.size());
    return r;
}

sim::ScanPoint Point(const Eigen::Vector3d& sensor_frame, worlds::Label label) {
    return {static_cast<float>(sensor_frame.x()),
            static_cast<float>(sensor_frame.y()),
            static_cast<float>(sensor_frame.z()),
            50.0f,
            0,
            0.0f,
            static_cast<std::uint16_t>(label)};
}

// Returns of the wire 40 m either side of the UAV (and of the tower face when given).
sim::RecordedFrame Scan(const sim::FlightRecord& r, int k, double tower_x = -1.0) {
    sim::RecordedFrame f;
    f.index = k;
    f.t_start = r.groundtruth[k].t;
    const Eigen::Vector3d p = r.groundtruth[k].T.translation();
    for (double x = p.x() - 40.0; x <= p.x() + 40.0; x += 0.5) {
        f.points.push_back(Point(Eigen::Vector3d(x, 0.0, 20.0) - p, worlds::Label::kConductor));
    }
    if (tower_x > 0.0) {
        for (double y = -10.0; y <= 10.0; y += 1.0) {
            for (double z = 2.0; z <= 30.0; z += 1.0) {
                f.points.push_back(
                    Point(Eigen::Vector3d(tower_x, y, z) - p, worlds::Label::kTower));
            }
        }
    }
    return f;
}

worlds::World WireWorld(bool with_tower) {
    worlds::World w;
    worlds::Wire wire;
    wire.curve = worlds::Catenary(Eigen::Vector3d(0, 0, 20), Eigen::Vector3d(2000, 0, 20), 1e9);
    w.wires.push_back(wire);
    if (with_tower) {  // a face across the line at x = 250 m
        const std::size_t a = w.mesh.AddVertex({250, -20, 0}), b = w.mesh.AddVertex({250, 20, 0});
        const std::size_t c = w.mesh.AddVertex({250, 20, 40}), d = w.mesh.AddVertex({250, -20, 40});
        w.mesh.AddTriangle(a, b, c, worlds::Label::kTower, 0);
        w.mesh.AddTriangle(a, c, d, worlds::Label::kTower, 0);
    }
    return w;
}

sim::ImuConfig WhiteAccelOnly() {
    sim::ImuConfig imu;
    imu.accelerometer_noise_density = 2e-3;
    imu.gyroscope_noise_density = 1e-4;
    imu.accelerometer_random_walk = 0.0;
    imu.gyroscope_random_walk = 0.0;
    return imu;
}

BoundOptions Priors() {
    BoundOptions o;
    o.position_prior_m = 0.01;
    o.velocity_prior_mps = 0.001;
    return o;
}

TEST(Bound, AlongAStraightWireTheVarianceGrowsAsDoubleIntegration) {
    const sim::FlightRecord r = LevelFlight(20.0);
    const worlds::World world = WireWorld(false);
    BoundRecursion bound(world, r, WhiteAccelOnly(), Priors());
    for (int k = 0; k < r.frames; ++k) bound.Add(Scan(r, k));
    const FrameBound& last = bound.frames().back();
    const double t = last.t;
    const double expected =
        std::sqrt(0.01 * 0.01 + std::pow(0.001 * t, 2) + 4e-6 * t * t * t / 3.0);
    std::printf(
        "t = %.1f s: along %.4f m (double integration %.4f m), lateral %.4f, vertical %.4f\n", t,
        last.along_m, expected, last.lateral_m, last.vertical_m);
    EXPECT_NEAR(last.along_m, expected, 0.15 * expected);
    EXPECT_LT(last.lateral_m, 0.005);
    EXPECT_LT(last.vertical_m, 0.005);
    for (std::size_t k = 10; k < bound.frames().size(); ++k) {
        EXPECT_GE(bound.frames()[k].along_m, bound.frames()[k - 1].along_m - 1e-9);
    }
}

TEST(Bound, OneTowerFaceResetsTheAlongSpanError) {
    const sim::FlightRecord r = LevelFlight(20.0);
    const worlds::World world = WireWorld(true);
    BoundRecursion bound(world, r, WhiteAccelOnly(), Priors());
    for (int k = 0; k + 1 < r.frames; ++k) bound.Add(Scan(r, k));
    const double before = bound.frames().back().along_m;
    bound.Add(Scan(r, r.frames - 1, 250.0));
    const FrameBound& after = bound.frames().back();
    EXPECT_GT(before, 0.05);
    EXPECT_LT(after.along_m, 0.005);
    EXPECT_GT(after.tower_returns, 100);
}

TEST(Bound, AMapErrorCommonToAWireIsNotAveragedAway) {
    const sim::FlightRecord r = LevelFlight(2.0);
    const worlds::World world = WireWorld(false);
    BoundOptions o = Priors();
    o.position_prior_m = 10.0;  // only the wire tells the lateral position
    o.map_error_m = 0.2;
    BoundRecursion bound(world, r, WhiteAccelOnly(), o);
    bound.Add(Scan(r, 0));
    EXPECT_NEAR(bound.frames().back().lateral_m, 0.2, 0.01);  // one wire: its map error
}

// With the ground in the map, returns from terrain sloping along the line fix the along-span
// position that the straight wire leaves free; without the option they count for nothing.
TEST(Bound, SlopedGroundFixesTheAlongSpanErrorWhenTheMapHoldsIt) {
    const sim::FlightRecord r = LevelFlight(20.0);
    worlds::World world = WireWorld(false);
    worlds::Terrain& t = world.terrain;  // z = 0.1 x, 4 m grid over the flight
    t.origin = Eigen::Vector2d(-100, -100);
    t.cell_m = 4.0;
    t.nx = 151, t.ny = 51;
    t.z.resize(static_cast<std::size_t>(t.nx) * t.ny);
    for (int iy = 0; iy < t.ny; ++iy) {
        for (int ix = 0; ix < t.nx; ++ix) t.z[iy * t.nx + ix] = 0.1 * (t.origin.x() + 4.0 * ix);
    }
    auto with_ground = [&](const sim::FlightRecord& flight, int k) {
        sim::RecordedFrame f = Scan(flight, k);
        const Eigen::Vector3d p = flight.groundtruth[k].T.translation();
        for (double x = p.x() - 30.0; x <= p.x() + 30.0; x += 2.0) {
            for (double y = -40.0; y <= 10.0; y += 5.0) {
                f.points.push_back(
                    Point(Eigen::Vector3d(x, y, 0.1 * x) - p, worlds::Label::kTerrain));
            }
        }
        return f;
    };
    double along[2];
    for (const bool terrain : {false, true}) {
        BoundOptions o = Priors();
        o.terrain = terrain;
        BoundRecursion bound(world, r, WhiteAccelOnly(), o);
        for (int k = 0; k < r.frames; ++k) bound.Add(with_ground(r, k));
        along[terrain] = bound.frames().back().along_m;
    }
    EXPECT_GT(along[0], 0.05);
    EXPECT_LT(along[1], 0.01);
}

}  // namespace
}  // namespace spanbench::loop
