// The bound's information set on a `full` map: the ground measured tile by tile and each tree
// against its true faces, and tree returns counted only when the map holds trees.
#include <gtest/gtest.h>

#include <cmath>

#include "spanbench/loop/bound.hpp"

namespace spanbench::loop {
namespace {

sim::FlightRecord LevelFlight(double duration_s) {
    sim::FlightRecord r;
    r.scan_period_s = 0.1;
    for (int i = 0; i * 0.005 <= duration_s + 1e-9; ++i) {
        const double t = i * 0.005;
        io::StampedPose p;
        p.t = t;
        p.T.translation() = Eigen::Vector3d(10.0 * t, -15.0, 15.0);
        r.trajectory.push_back(p);
        r.imu.push_back({t, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 9.80665)});
        if (i % 20 == 0) r.groundtruth.push_back(p);
    }
    r.frames = static_cast<int>(r.groundtruth.size());
    return r;
}

sim::ScanPoint Point(const Eigen::Vector3d& s, worlds::Label label) {
    return {static_cast<float>(s.x()),
            static_cast<float>(s.y()),
            static_cast<float>(s.z()),
            50.0f,
            0,
            0.0f,
            static_cast<std::uint16_t>(label)};
}

void AddQuad(worlds::World& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c, const Eigen::Vector3d& d, worlds::Label label, int id) {
    const std::size_t ia = w.mesh.AddVertex(a), ib = w.mesh.AddVertex(b);
    const std::size_t ic = w.mesh.AddVertex(c), id_ = w.mesh.AddVertex(d);
    w.mesh.AddTriangle(ia, ib, ic, label, id);
    w.mesh.AddTriangle(ia, ic, id_, label, id);
}

// A `full` map's ground is measured tile by tile against the true terrain (the rms height of
// its points off the towers), a tree like a tower against its true faces; a `paper` map holds
// neither.
TEST(Bound, AFullMapsGroundTilesAndTreesHaveTheirOwnMeasuredErrors) {
    worlds::World world;
    AddQuad(world, {250, -20, 0}, {250, 20, 0}, {250, 20, 40}, {250, -20, 40},
            worlds::Label::kTower, 0);
    worlds::Terrain& t = world.terrain;  // flat z = 0 over x in [0, 400), y in [-100, 100)
    t.origin = Eigen::Vector2d(0, -100);
    t.cell_m = 4.0;
    t.nx = 101, t.ny = 51;
    t.z.assign(static_cast<std::size_t>(t.nx) * t.ny, 0.0);
    {  // a tree's face: a vertical quad at x = 100, labelled vegetation, instance 7
        const std::size_t a = world.mesh.AddVertex({100, -60, 0}),
                          b = world.mesh.AddVertex({100, -50, 0});
        const std::size_t c = world.mesh.AddVertex({100, -50, 10}),
                          d = world.mesh.AddVertex({100, -60, 10});
        world.mesh.AddTriangle(a, b, c, worlds::Label::kVegetation, 7);
        world.mesh.AddTriangle(a, c, d, worlds::Label::kVegetation, 7);
    }
    localizer::PriorMap map;
    map.content = localizer::MapContent::kFull;
    for (double x = 2.0; x < 48.0; x += 2.0) {  // one tile 4 cm high, the next 10 cm
        for (double y = 2.0; y < 23.0; y += 2.0) {
            map.towers.emplace_back(x, y, x < kGroundTileM ? 0.04f : 0.10f);
        }
    }
    for (double y = -59.0; y <= -51.0; y += 0.5) {  // the tree mapped 0.2 m in front
        for (double z = 1.0; z <= 9.0; z += 0.5) map.towers.emplace_back(100.2f, y, z);
    }
    const MapElementErrors e = MeasureMapErrors(map, world);
    ASSERT_EQ(e.ground.size(), 2u);
    EXPECT_NEAR(e.ground.at(GroundTile({10, 10, 0})), 0.04, 1e-6);
    EXPECT_NEAR(e.ground.at(GroundTile({30, 10, 0})), 0.10, 1e-6);
    ASSERT_EQ(e.trees.size(), 1u);
    EXPECT_NEAR(e.trees.at(7), 0.2 / std::sqrt(3.0), 1e-3);
    map.content = localizer::MapContent::kPaper;
    const MapElementErrors paper = MeasureMapErrors(map, world);
    EXPECT_TRUE(paper.ground.empty());
    EXPECT_TRUE(paper.trees.empty());
}

// Tree returns count only when the bound is told the map holds trees, with the tree's error.
TEST(Bound, TreeReturnsCountOnlyOnAMapThatHoldsThem) {
    const sim::FlightRecord r = LevelFlight(1.0);
    worlds::World world;
    const std::size_t a = world.mesh.AddVertex({30, -20, 0}), b = world.mesh.AddVertex({30, 20, 0});
    const std::size_t c = world.mesh.AddVertex({30, 20, 40}),
                      d = world.mesh.AddVertex({30, -20, 40});
    world.mesh.AddTriangle(a, b, c, worlds::Label::kVegetation, 3);
    world.mesh.AddTriangle(a, c, d, worlds::Label::kVegetation, 3);
    auto scan = [&](int k) {
        sim::RecordedFrame f;
        f.index = k;
        f.t_start = r.groundtruth[k].t;
        const Eigen::Vector3d p = r.groundtruth[k].T.translation();
        for (double y = -10.0; y <= 10.0; y += 1.0) {
            for (double z = 5.0; z <= 25.0; z += 1.0) {
                f.points.push_back(
                    Point(Eigen::Vector3d(30, y, z) - p, worlds::Label::kVegetation));
            }
        }
        return f;
    };
    double along[2];
    for (const bool trees : {false, true}) {
        BoundOptions o;
        o.position_prior_m = 0.01;
        o.velocity_prior_mps = 0.001;
        o.trees = trees;
        o.map.emplace();
        o.map->trees[3] = 0.05;
        BoundRecursion bound(world, r, sim::ImuConfig{}, o);
        bound.Add(scan(0));
        along[trees] = bound.frames().back().along_m;
    }
    EXPECT_NEAR(along[0], 0.01, 1e-4);  // the prior
    EXPECT_LT(along[1], 0.01);
    EXPECT_GT(along[1], 0.005);  // the tree's 5 cm offset against the 1 cm prior
}

}  // namespace
}  // namespace spanbench::loop
