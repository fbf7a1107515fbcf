// The physical-limit recursion on an analytic case: a straight, level wire and no tower. The
// wire fixes lateral and vertical position (and tilt), not the position along it, whose
// variance grows as the IMU's double integration σ_p0² + σ_v0² t² + σ_a² t³/3; one tower face
// across the line resets it. A map error common to a wire persists from scan to scan and is
// not averaged away; each element has its own, and only what the map holds counts.
#include "spanbench/loop/bound.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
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

// Returns of the wires (at y = `wires_y`, 20 m high) 40 m either side of the UAV (and of the
// tower face when given).
sim::RecordedFrame Scan(const sim::FlightRecord& r, int k, double tower_x = -1.0,
                        const std::vector<double>& wires_y = {0.0}) {
    sim::RecordedFrame f;
    f.index = k;
    f.t_start = r.groundtruth[k].t;
    const Eigen::Vector3d p = r.groundtruth[k].T.translation();
    for (const double y : wires_y) {
        for (double x = p.x() - 40.0; x <= p.x() + 40.0; x += 0.5) {
            f.points.push_back(Point(Eigen::Vector3d(x, y, 20.0) - p, worlds::Label::kConductor));
        }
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

worlds::World WireWorld(bool with_tower, const std::vector<double>& wires_y = {0.0}) {
    worlds::World w;
    for (const double y : wires_y) {
        worlds::Wire wire;
        wire.curve =
            worlds::Catenary(Eigen::Vector3d(-100, y, 20), Eigen::Vector3d(2000, y, 20), 1e9);
        w.wires.push_back(wire);
    }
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

// One straight wire off by an unknown offset of σ_m, the position prior wide: however many
// scans, the lateral bound stays σ_m (the wire's offset is the same unknown every scan). Drawn
// anew at every scan (forget_after_s = 0, the old bound) the scans average it away.
TEST(Bound, APersistentMapOffsetIsNotAveragedAway) {
    const sim::FlightRecord r = LevelFlight(20.0);
    const worlds::World world = WireWorld(false);
    BoundOptions o = Priors();
    o.position_prior_m = 10.0;  // only the wire tells the lateral position
    o.map_error_m = 0.2;
    double lateral[2];
    for (const double forget : {5.0, 0.0}) {
        o.forget_after_s = forget;
        BoundRecursion bound(world, r, WhiteAccelOnly(), o);
        for (int k = 0; k < r.frames; ++k) {
            bound.Add(Scan(r, k));
            if (k == 0) EXPECT_NEAR(bound.frames().back().lateral_m, 0.2, 0.002);  // either way
            if (forget > 0.0) {
                EXPECT_NEAR(bound.frames().back().lateral_m, 0.2, 0.002) << "scan " << k;
                EXPECT_NEAR(bound.frames().back().vertical_m, 0.2, 0.002) << "scan " << k;
                EXPECT_EQ(bound.frames().back().map_states, 1);
            }
        }
        lateral[forget > 0.0] = bound.frames().back().lateral_m;
    }
    std::printf("after %d scans: lateral %.4f m persistent, %.4f m drawn anew per scan\n", r.frames,
                lateral[1], lateral[0]);
    EXPECT_LT(lateral[0], 0.5 * lateral[1]);
}

// One scan against the closed form, brute force: P⁺ = P − P Hᵀ (H P Hᵀ + R)⁻¹ H P with the
// map offset folded into the noise, R = σ² I + σ_m² A Aᵀ (rows of A the normals): what the
// augmented state gives after marginalising the offset, and exactly the old per-scan bound.
// (σ on both normals: the isotropic model; the beam model's noise is bound_noise_test's.)
TEST(Bound, OneScanEqualsTheClosedFormWithTheOffsetInTheNoise) {
    const sim::FlightRecord r = LevelFlight(1.0);
    const worlds::World world = WireWorld(false);
    BoundOptions o = Priors();
    o.beam_model = false;
    o.position_prior_m = 1.0;
    o.attitude_prior_deg = 1.0;
    o.map_error_m = 0.1;
    const sim::RecordedFrame scan = Scan(r, 0);
    const Eigen::Vector3d t(1, 0, 0), n1 = t.cross(Eigen::Vector3d::UnitZ()), n2 = t.cross(n1);
    const int m = 2 * static_cast<int>(scan.points.size());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m, 15), A(m, 3);
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        const sim::ScanPoint& q = scan.points[i];
        const Eigen::Vector3d lever(q.x, q.y, q.z);  // w − p
        for (int j = 0; j < 2; ++j) {
            const Eigen::Vector3d n = j == 0 ? n1 : n2;
            H.block<1, 3>(2 * i + j, 0) = n.transpose();
            H.block<1, 3>(2 * i + j, 6) = lever.cross(n).transpose();  // −nᵀ[lever]×
            A.row(2 * i + j) = n.transpose();
        }
    }
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(15, 15);
    P.diagonal().segment<3>(0).setConstant(1.0);
    P.diagonal().segment<3>(3).setConstant(1e-6);
    P.diagonal().segment<3>(6).setConstant(std::pow(M_PI / 180.0, 2));
    const Eigen::MatrixXd R =
        0.03 * 0.03 * Eigen::MatrixXd::Identity(m, m) + 0.1 * 0.1 * A * A.transpose();
    const Eigen::MatrixXd S = H * P * H.transpose() + R;
    const Eigen::MatrixXd expected = P - P * H.transpose() * S.ldlt().solve(H * P);
    for (const double forget : {5.0, 0.0}) {
        o.forget_after_s = forget;
        BoundRecursion bound(world, r, WhiteAccelOnly(), o);
        bound.Add(scan);
        const Eigen::MatrixXd got = bound.covariance();
        EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9 + 1e-6 * expected.norm())
            << "forget_after_s " << forget << "\n"
            << (got - expected).block<9, 9>(0, 0);
        EXPECT_EQ(bound.ElementCovariance(0, 0).has_value(), forget > 0.0);
    }
}

// Each wire its own σ: two parallel wires off by independent offsets σ₁, σ₂ fix the lateral
// position to (σ₁⁻² + σ₂⁻²)^(−1/2); a wire with no error gives the perfect map's information;
// a wire the map does not hold gives none.
TEST(Bound, EachWireCountsWithItsOwnErrorAndOnlyIfMapped) {
    const sim::FlightRecord r = LevelFlight(2.0);
    const std::vector<double> ys = {0.0, 3.0};
    const worlds::World world = WireWorld(false, ys);
    auto run = [&](const std::optional<MapElementErrors>& map, double map_error_m) {
        BoundOptions o = Priors();
        o.position_prior_m = 10.0;
        o.map_error_m = map_error_m;
        o.map = map;
        BoundRecursion bound(world, r, WhiteAccelOnly(), o);
        for (int k = 0; k < r.frames; ++k) bound.Add(Scan(r, k, -1.0, ys));
        return std::make_pair(bound.frames().back(), Eigen::MatrixXd(bound.covariance()));
    };
    MapElementErrors both;
    both.wires = {{0, 0.1}, {1, 0.3}};
    const FrameBound two = run(both, 5.0).first;  // map_error_m is for elements not listed
    EXPECT_NEAR(two.lateral_m, 1.0 / std::sqrt(1.0 / 0.01 + 1.0 / 0.09), 0.002);
    EXPECT_EQ(two.map_states, 2);

    MapElementErrors exact;
    exact.wires = {{0, 0.0}, {1, 0.0}};
    const Eigen::MatrixXd perfect = run(std::nullopt, 0.0).second;
    const Eigen::MatrixXd listed = run(exact, 5.0).second;
    EXPECT_LT((listed - perfect).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(std::sqrt(perfect(1, 1)), 0.005);

    MapElementErrors one;  // the map holds wire 1 only: wire 0's returns count for nothing
    one.wires = {{1, 0.3}};
    const FrameBound only = run(one, 0.0).first;
    EXPECT_NEAR(only.lateral_m, 0.3, 0.003);
    EXPECT_EQ(only.wire_returns, 161);
    const FrameBound none = run(MapElementErrors{}, 0.0).first;
    EXPECT_GT(none.lateral_m, 9.9);
    EXPECT_EQ(none.wire_returns, 0);
}

// The map's own errors measured against the truth: a wire model 0.3 m aside and 0.4 m above a
// level wire (0.5 m off: σ = 0.5/√2 per axis across it); a tower face mapped 0.1 m behind.
TEST(Bound, MeasuredMapErrorsAreEachElementsOwn) {
    const worlds::World world = WireWorld(true, {0.0, 30.0});
    localizer::PriorMap map;
    localizer::WireModel wire;  // along x: yaw π/2, y' = x, lateral x' = −y
    wire.end_a = Eigen::Vector3f(0, 0.3f, 20.4f);
    wire.end_b = Eigen::Vector3f(2000, 0.3f, 20.4f);
    wire.curve_a = Eigen::Vector2f(10, 20.4f);
    wire.curve_b = Eigen::Vector2f(1990, 20.4f);
    wire.coefficients = {20.4};
    map.wires.push_back(wire);
    for (double y = -19.0; y <= 19.0; y += 0.5) {
        for (double z = 1.0; z <= 39.0; z += 0.5) map.towers.emplace_back(250.1f, y, z);
    }
    const MapElementErrors e = MeasureMapErrors(map, world);
    ASSERT_EQ(e.wires.size(), 1u);                           // wire 1 (y = 30 m) is not in the map
    EXPECT_NEAR(e.wires.at(0), 0.5 / std::sqrt(2.0), 1e-3);  // the true wire sags 0.6 mm
    ASSERT_EQ(e.towers.size(), 1u);
    EXPECT_NEAR(e.towers.at(0), 0.1 / std::sqrt(3.0), 1e-3);
}

// On a full map a twin bundle's raw points at the crossarm (0.5-1 m in front of the face) are
// kept apart from the tower's: mixed in, they would pull its measured offset from 0.1 to
// (1521 * 0.1 + 500 * 0.75) / 2021 = 0.26 m.
TEST(Bound, MeasuredTowerErrorIgnoresTheRawWirePoints) {
    const worlds::World world = WireWorld(true);
    localizer::PriorMap map;
    map.content = localizer::MapContent::kFull;
    for (double y = -19.0; y <= 19.0; y += 1.0) {
        for (double z = 1.0; z <= 39.0; z += 1.0) map.towers.emplace_back(250.1f, y, z);
    }
    for (int i = 0; i < 250; ++i) {
        for (const float y : {-0.2f, 0.2f})
            map.wire_points.emplace_back(250.501f + 0.002f * i, y, 20.0f);
    }
    const MapElementErrors e = MeasureMapErrors(map, world);
    ASSERT_EQ(e.towers.size(), 1u);
    EXPECT_NEAR(e.towers.at(0), 0.1 / std::sqrt(3.0), 1e-3);
    localizer::PriorMap mixed = map;  // the wrong cloud
    mixed.towers.insert(mixed.towers.end(), map.wire_points.begin(), map.wire_points.end());
    const MapElementErrors wrong = MeasureMapErrors(mixed, world);
    ASSERT_EQ(wrong.towers.size(), 1u);
    EXPECT_NEAR(wrong.towers.at(0), 0.26 / std::sqrt(3.0), 0.01);
}

// The Monte Carlo errors of the optimal estimator have the bound's covariance: along the
// straight wire their mean square over the runs matches the bound's rms (400 runs).
TEST(Bound, MonteCarloErrorsOfTheOptimalEstimatorHaveTheBoundsSpread) {
    const sim::FlightRecord r = LevelFlight(10.0);
    const worlds::World world = WireWorld(false);
    BoundOptions o = Priors();
    o.map_error_m = 0.05;
    o.monte_carlo_runs = 400;
    BoundRecursion bound(world, r, WhiteAccelOnly(), o);
    for (int k = 0; k < r.frames; ++k) bound.Add(Scan(r, k));
    const BoundSummary s = bound.Summary();
    ASSERT_EQ(s.along_rms_runs_m.size(), 400u);
    double mean_sq = 0.0;
    for (const double a : s.along_rms_runs_m) mean_sq += a * a / 400.0;
    std::printf("along: bound rms %.4f m, Monte Carlo rms %.4f m\n", s.along_rms_m,
                std::sqrt(mean_sq));
    EXPECT_NEAR(std::sqrt(mean_sq), s.along_rms_m, 0.1 * s.along_rms_m);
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
