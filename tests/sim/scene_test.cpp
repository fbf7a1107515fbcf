// Embree wrappers and the world scene: errors become exceptions, hits resolve to labels/wires.
#include <gtest/gtest.h>

#include <utility>

#include "fixtures.hpp"
#include "spanbench/sim/embree_scene.hpp"

namespace spanbench::sim {
namespace {

TEST(EmbreeDevice, ErrorCallbackBecomesAnException) {
    const EmbreeDevice device;
    EXPECT_NO_THROW(device.Check("fresh device"));
    RTCGeometry g = rtcNewGeometry(device.get(), static_cast<RTCGeometryType>(9999));
    if (g) rtcReleaseGeometry(g);
    EXPECT_THROW(device.Check("bad geometry type"), std::runtime_error);
}

TEST(EmbreeDevice, MoveTransfersOwnership) {
    EmbreeDevice a;
    const RTCDevice raw = a.get();
    EmbreeDevice b(std::move(a));
    EXPECT_EQ(b.get(), raw);
    EXPECT_EQ(a.get(), nullptr);  // NOLINT(bugprone-use-after-move): moved-from is empty
    EmbreeScene s(b);
    EmbreeScene t(std::move(s));
    EXPECT_NE(t.get(), nullptr);
    EXPECT_EQ(s.get(), nullptr);  // NOLINT(bugprone-use-after-move)
}

// Casts one ray straight down from (x, y, 50) and resolves what it hits.
SurfaceHit Down(const WorldScene& scene, double x, double y) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(x), rh.ray.org_y = static_cast<float>(y);
    rh.ray.org_z = 50.0f;
    rh.ray.dir_z = -1.0f;
    rh.ray.tfar = 1000.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.scene(), &context, &rh);
    return scene.Resolve(rh.hit.geomID, rh.hit.primID);
}

TEST(WorldScene, HitsResolveToLabelsAndWires) {
    worlds::World w;
    test::AddQuad(w, {-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0},
                  worlds::Label::kTerrain);
    test::AddQuad(w, {10, 10, 5}, {12, 10, 5}, {12, 12, 5}, {10, 12, 5}, worlds::Label::kTower);
    test::AddWire(w, {-20, -30, 20}, {-20, 30, 20}, 1e5, 0.03);
    test::AddWire(w, {-25, -30, 20}, {-25, 30, 20}, 1e5, 0.03);
    w.wires[1].label = worlds::Label::kShieldWire;
    const WorldScene scene(w);
    EXPECT_EQ(scene.triangle_count(), 4u);
    EXPECT_GT(scene.curve_segment_count(), 2u);
    EXPECT_EQ(Down(scene, 0, 0).label, worlds::Label::kTerrain);
    EXPECT_EQ(Down(scene, 11, 11).label, worlds::Label::kTower);
    const SurfaceHit a = Down(scene, -20, 3), b = Down(scene, -25, -7);
    EXPECT_EQ(a.label, worlds::Label::kConductor);
    EXPECT_EQ(a.wire, 0);
    EXPECT_EQ(b.label, worlds::Label::kShieldWire);
    EXPECT_EQ(b.wire, 1);
    EXPECT_NEAR(a.albedo, AlbedoOf(worlds::Label::kConductor), 1e-12);
    // 2 cm beside the 15 mm radius: the ray misses the curve and lands on the terrain.
    EXPECT_EQ(Down(scene, -20.035, 3).label, worlds::Label::kTerrain);
    EXPECT_EQ(Down(scene, -20.010, 3).label, worlds::Label::kConductor);
}

}  // namespace
}  // namespace spanbench::sim
