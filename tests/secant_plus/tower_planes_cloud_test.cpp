// secant_plus's tower planes come from the map's non-wire cloud: the raw points of a twin
// bundle (two parallel conductors 0.45 m apart) span a plane, so the full cloud would offer
// the filter point-to-plane residuals on a conductor pair.
#include <gtest/gtest.h>

#include "iterated_update.hpp"

namespace spanbench::localizer {
namespace {

PriorMap TowerAndTwinBundle() {
    PriorMap map;
    map.content = MapContent::kFull;
    for (float y = -2.0f; y <= 2.0f; y += 0.25f) {  // a tower face in x = 0
        for (float z = 0.0f; z <= 30.0f; z += 0.25f) map.towers.emplace_back(0.0f, y, z);
    }
    for (float x = 5.0f; x <= 60.0f; x += 0.25f) {  // the bundle, level at z = 25 m
        map.wire_points.emplace_back(x, -0.225f, 25.0f);
        map.wire_points.emplace_back(x, 0.225f, 25.0f);
    }
    return map;
}

TEST(SecantPlusTowerPlanes, ComeFromTheNonWireCloud) {
    const PriorMap map = TowerAndTwinBundle();
    const WireAidConfig c;
    const Eigen::Vector3d on_bundle(30.0, 0.225, 25.0), on_face(0.0, 0.3, 15.0);
    LocalPlane plane;
    const MapFeatures features(map, c);
    EXPECT_TRUE(features.planes.PlaneAt(on_face, &plane));
    EXPECT_FALSE(features.planes.PlaneAt(on_bundle, &plane));
    PriorMap mixed = map;  // the wrong cloud: the wire points among the towers'
    mixed.towers.insert(mixed.towers.end(), map.wire_points.begin(), map.wire_points.end());
    const MapFeatures wrong(mixed, c);
    ASSERT_TRUE(wrong.planes.PlaneAt(on_bundle, &plane));
    EXPECT_GT(std::abs(plane.n.z()), 0.99);  // a level "plane" through both conductors
}

}  // namespace
}  // namespace spanbench::localizer
