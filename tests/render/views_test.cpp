// Standard views frame what they should: the corridor in the top view, a span in the side view,
// the UAV in the chase view.
#include "spanbench/render/views.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spanbench::render {
namespace {

// Three towers along a line heading `heading_deg` from east, with one wire per span.
worlds::World ThreeTowers(double heading_deg = 30.0) {
    worlds::World w;
    const double h = heading_deg * M_PI / 180.0;
    const Eigen::Vector3d dir(std::cos(h), std::sin(h), 0.0);
    for (int i = 0; i < 3; ++i) {
        worlds::Tower t;
        t.id = i;
        t.base = 300.0 * i * dir + Eigen::Vector3d(1000, 2000, 100 + 5 * i);
        t.height_m = 40.0;
        w.towers.push_back(t);
    }
    for (int i = 0; i < 2; ++i) {
        worlds::Wire wire;
        wire.span = i;
        wire.curve = worlds::Catenary(w.towers[i].base + Eigen::Vector3d(0, 0, 35),
                                      w.towers[i + 1].base + Eigen::Vector3d(0, 0, 35), 900.0);
        w.wires.push_back(wire);
    }
    return w;
}

TEST(ViewsTest, TopViewShowsTheWholeCorridorLeftToRight) {
    for (double heading : {30.0, 80.0, -100.0}) {
        SCOPED_TRACE(heading);
        const worlds::World w = ThreeTowers(heading);
        const Camera c = TopCamera(w, {}, 16.0 / 9.0);
        double last_x = -1.0;
        for (const auto& t : w.towers) {
            const Projection p = Project(c, 1280, 720, t.base);
            ASSERT_TRUE(p.visible);
            EXPECT_GT(p.pixel.x(), last_x);
            last_x = p.pixel.x();
        }
        // The middle tower is the corridor's centre; the corridor spans most of the width.
        const Projection mid = Project(c, 1280, 720, w.towers[1].base);
        EXPECT_NEAR(mid.pixel.x(), 640.0, 1.0);
        EXPECT_NEAR(mid.pixel.y(), 360.0, 1.0);
        const double first = Project(c, 1280, 720, w.towers.front().base).pixel.x();
        EXPECT_GT(last_x - first, 0.5 * 1280);
    }
}

TEST(ViewsTest, SideViewShowsTheSpanWithItsSag) {
    const worlds::World w = ThreeTowers();
    const Camera c = SideCamera(w, 1, 16.0 / 9.0);
    const Projection a = Project(c, 1280, 720, w.towers[1].base + Eigen::Vector3d(0, 0, 40));
    const Projection b = Project(c, 1280, 720, w.towers[2].base + Eigen::Vector3d(0, 0, 40));
    ASSERT_TRUE(a.visible);
    ASSERT_TRUE(b.visible);
    EXPECT_LT(a.pixel.x(), b.pixel.x());
    // The lowest point of the wire lies below (larger y) both attachment points.
    const auto& curve = w.wires[1].curve;
    const Projection low = Project(c, 1280, 720, curve.Point(curve.LowestS()));
    const Projection end = Project(c, 1280, 720, curve.p0());
    EXPECT_GT(low.pixel.y(), end.pixel.y() + 5.0);
    EXPECT_THROW(SideCamera(w, 2, 1.0), std::out_of_range);
    EXPECT_THROW(SideCamera(w, -1, 1.0), std::out_of_range);
}

TEST(ViewsTest, ChaseCameraKeepsTheUavAheadAndBelowCentre) {
    const Eigen::Vector3d uav(10, 20, 150);
    const Camera c = ChaseCamera(uav, Eigen::Vector3d(0, 1, 0.3));
    EXPECT_NEAR(c.eye.x(), 10.0, 1e-9);
    EXPECT_LT(c.eye.y(), 20.0);  // behind, heading north
    const Projection p = Project(c, 1280, 720, uav);
    ASSERT_TRUE(p.visible);
    EXPECT_NEAR(p.pixel.x(), 640.0, 1e-6);
    EXPECT_GT(p.pixel.y(), 360.0);
}

}  // namespace
}  // namespace spanbench::render

namespace spanbench::render {
namespace {

TEST(ViewsTest, TerrainStrideKeepsCellsSmallOnScreen) {
    Camera c;
    EXPECT_EQ(TerrainStride(c, 720, 4.0), 1);  // perspective: near cells are large
    c.orthographic = true;
    c.ortho_height_m = 720.0;                  // 1 m per pixel: 4 m cells are 4 px
    EXPECT_EQ(TerrainStride(c, 720, 4.0), 2);  // 8 px cells
    c.ortho_height_m = 72.0;                   // 10 px per metre
    EXPECT_EQ(TerrainStride(c, 720, 4.0), 1);
    c.ortho_height_m = 72000.0;
    EXPECT_EQ(TerrainStride(c, 720, 4.0), 8);  // clamped
}

}  // namespace
}  // namespace spanbench::render
