// secant_plus's tower acquisition (tower_search.hpp) on an analytic lattice box: front and
// back faces 3 m apart along the line, side faces and a cross-arm. Entering it 2.9 m off
// along the line, point-to-plane ICP locks onto the back face moved onto the front one; the
// search finds the true basin and the iterated update then lands on the truth.
#include "tower_search.hpp"

#include <gtest/gtest.h>

#include "iterated_update.hpp"

namespace spanbench::localizer {
namespace {

constexpr float kStep = 0.2f;  // the map cloud's spacing (its voxel)

PriorMap LatticeBox() {
    PriorMap map;
    map.content = MapContent::kPaper;
    map.voxel_m = kStep;
    for (float z = 0.0f; z <= 30.0f; z += kStep) {
        for (float y = -1.5f; y <= 1.5f; y += kStep) {  // front and back faces, x = 0 and 3
            map.towers.emplace_back(0.0f, y, z);
            map.towers.emplace_back(3.0f, y, z);
        }
        for (float x = kStep; x < 3.0f; x += kStep) {  // side faces, y = +-1.5
            map.towers.emplace_back(x, -1.5f, z);
            map.towers.emplace_back(x, 1.5f, z);
        }
    }
    for (float x = 0.0f; x <= 3.0f; x += kStep) {  // the cross-arm's lower chord plane
        for (float y = -9.0f; y <= 9.0f; y += kStep) map.towers.emplace_back(x, y, 26.0f);
    }
    map.tower_boxes.push_back({Eigen::Vector3f(0, -9, 0), Eigen::Vector3f(3, 9, 30)});
    return map;
}

// The scan from the true IMU pose (level, 25 m before the box): every map point nearer than
// 60 m, off the voxel grid by a deterministic few millimetres, in the body frame.
std::vector<BodyPoint> ScanFrom(const PriorMap& map, const Eigen::Vector3d& p_true) {
    std::vector<BodyPoint> pts;
    for (std::size_t i = 0; i < map.towers.size(); i += 3) {
        const Eigen::Vector3d w = map.towers[i].cast<double>();
        const Eigen::Vector3d jitter(0.004 * std::sin(0.7 * double(i)), 0.0, 0.0);
        if ((w - p_true).norm() < 60.0) pts.push_back({w + jitter - p_true, 0.03 * 0.03});
    }
    return pts;
}

WireAidConfig Fresh() {
    WireAidConfig c;
    c.map_error_persists = false;  // map offsets drawn afresh: no consider columns
    return c;
}

Matrix15d PriorWithAlong(double sigma_along_m) {
    Matrix15d P = Matrix15d::Identity() * 1e-6;
    P.block<3, 3>(eskf::kP, eskf::kP) =
        Eigen::Vector3d(sigma_along_m * sigma_along_m, 0.05 * 0.05, 0.05 * 0.05).asDiagonal();
    return P;
}

struct Fixture {
    PriorMap map = LatticeBox();
    WireAidConfig c = Fresh();
    MapFeatures features{map, c};
    Eigen::Vector3d p_true{-25.0, 0.3, 22.0};
    std::vector<BodyPoint> pts = ScanFrom(map, p_true);
    NominalState Predicted(double along_error_m) const {
        NominalState x;
        x.p = p_true + Eigen::Vector3d(along_error_m, 0.0, 0.0);
        return x;
    }
    UpdateResult Update(const NominalState& x, const Matrix15d& P) const {
        const ShapeStates none = ShapeStates::Prior(features, c, 0);
        return IteratedUpdate(x, P, Matrix15Xd(15, 0), none, pts, features, {c, 10, 1e-4, 1e-5});
    }
};

TEST(SecantPlusTowerSearch, FindsTheTrueBasinAFaceWidthAway) {
    const Fixture f;
    const TowerSearch s = SearchTowerShift(f.Predicted(2.9), PriorWithAlong(2.0).block<3, 3>(0, 0),
                                           f.pts, {}, f.features, f.c);
    ASSERT_TRUE(s.searched);
    ASSERT_TRUE(s.shift.has_value());
    EXPECT_NEAR(s.shift->x(), -2.9, f.c.plane_radius_m / 4.0);  // within one candidate step
    EXPECT_NEAR(s.shift->y(), 0.0, 1e-9);
    EXPECT_NEAR(s.shift->z(), 0.0, 1e-9);
    EXPECT_FALSE(s.ambiguous);  // the side faces and the cross-arm fit only the truth
}

TEST(SecantPlusTowerSearch, NoneWhenTheIekfReachesOrThePredictionIsBest) {
    const Fixture f;
    const Eigen::Matrix3d narrow = PriorWithAlong(0.3).block<3, 3>(0, 0);  // < radius / 3
    EXPECT_FALSE(SearchTowerShift(f.Predicted(2.9), narrow, f.pts, {}, f.features, f.c).searched);
    const Eigen::Matrix3d wide = PriorWithAlong(2.0).block<3, 3>(0, 0);
    const TowerSearch at_truth =
        SearchTowerShift(f.Predicted(0.0), wide, f.pts, {}, f.features, f.c);
    EXPECT_TRUE(at_truth.searched);
    EXPECT_FALSE(at_truth.shift);
    EXPECT_FALSE(at_truth.ambiguous);
    EXPECT_FALSE(SearchTowerShift(f.Predicted(2.9), wide, {}, {}, f.features, f.c).searched);
    // Points a wire explains are no tower evidence: all of them marked, nothing to search.
    const std::vector<int> all_on_wire(f.pts.size(), 0);
    EXPECT_FALSE(
        SearchTowerShift(f.Predicted(2.9), wide, f.pts, all_on_wire, f.features, f.c).searched);
}

// A scan of the front face alone fits the map's front face (the truth) and its back face (a
// face width on) about equally: ambiguous, so the update leaves the tower points out.
TEST(SecantPlusTowerSearch, OneFaceAloneIsAmbiguousAndTheUpdateWaits) {
    Fixture f;
    std::vector<BodyPoint> front;
    for (const BodyPoint& b : f.pts) {
        const Eigen::Vector3d w = b.p + f.p_true;
        if (std::abs(w.x()) < 0.05 && w.z() < 25.0) front.push_back(b);
    }
    ASSERT_GT(front.size(), 100u);
    const Matrix15d P = PriorWithAlong(2.0);
    const TowerSearch s =
        SearchTowerShift(f.Predicted(2.9), P.block<3, 3>(0, 0), front, {}, f.features, f.c);
    EXPECT_TRUE(s.ambiguous);
    f.pts = front;
    const UpdateResult u = f.Update(f.Predicted(2.9), P);
    EXPECT_EQ(u.tower_points, 0);
    EXPECT_NEAR(std::sqrt(u.P(eskf::kP, eskf::kP)), 2.0, 1e-6);  // nothing learnt along
}

// Points that lie on no mapped steel at any shift (clutter the map does not hold, a tower part
// it missed) give a minimum somewhere all the same: fewer than 10 inliers there is no fix.
TEST(SecantPlusTowerSearch, PointsThatFitNowhereAreNoFix) {
    Fixture f;
    std::vector<BodyPoint> clutter;
    for (int i = 0; i < 150; ++i) {  // just over the faces' top (z = 30): in the grown box
        const Eigen::Vector3d w(1.5 + std::sin(1.3 * i), std::cos(0.7 * i),
                                30.5 + 0.45 * std::abs(std::sin(0.3 * i)));
        clutter.push_back({w - f.p_true, 0.03 * 0.03});
    }
    const Matrix15d P = PriorWithAlong(0.6);
    const TowerSearch s =
        SearchTowerShift(f.Predicted(0.0), P.block<3, 3>(0, 0), clutter, {}, f.features, f.c);
    ASSERT_TRUE(s.searched);
    EXPECT_LT(s.inliers, 10);
    EXPECT_TRUE(s.ambiguous);
}

// One laser's returns are a line: a ring across the ground 5 m before a tower fits the
// tower's lowest horizontal bracing when shifted 5 m along, as sharply as a tower would. A
// tower answers with points of several lasers; a best explained by one ring is no fix.
TEST(SecantPlusTowerSearch, OneRingsLineIsNoFix) {
    PriorMap map;
    map.content = MapContent::kPaper;
    map.voxel_m = kStep;
    for (float y = -1.5f; y <= 1.5f; y += kStep) map.towers.emplace_back(3.0f, y, 2.0f);
    for (float z = 0.0f; z <= 30.0f; z += kStep) {  // the four legs
        for (float x : {0.0f, 3.0f}) {
            for (float y : {-1.5f, 1.5f}) map.towers.emplace_back(x, y, z);
        }
    }
    map.tower_boxes.push_back({Eigen::Vector3f(0, -1.5, 0), Eigen::Vector3f(3, 1.5, 30)});
    const WireAidConfig c = Fresh();
    const MapFeatures features(map, c);
    const Eigen::Vector3d p_true(-25.0, 0.3, 22.0);
    std::vector<BodyPoint> ring;
    for (double y = -1.4; y <= 1.4; y += 0.15) {
        ring.push_back({Eigen::Vector3d(-2.0, y, 2.0) - p_true, 0.03 * 0.03});
    }
    NominalState x;
    x.p = p_true;
    const Eigen::Matrix3d P = PriorWithAlong(2.0).block<3, 3>(0, 0);
    const TowerSearch s = SearchTowerShift(x, P, ring, {}, features, c);
    ASSERT_TRUE(s.searched);
    ASSERT_TRUE(s.shift.has_value());  // the line does fit the bracing 5 m on
    EXPECT_NEAR(s.shift->x(), 5.0, c.plane_radius_m / 4.0);
    EXPECT_GE(s.inliers, 10);
    EXPECT_TRUE(s.ambiguous);  // ... but one ring tells no tower: no update from it
    WireAidConfig no_ring_rule = c;
    no_ring_rule.ring_spacing_deg = 0.0;
    EXPECT_FALSE(SearchTowerShift(x, P, ring, {}, features, no_ring_rule).ambiguous);
}

// The truth beyond the search's reach (2 m off, +-3.3 sigma = 1.8 m: an overconfident
// prediction): the best lies at the search's end, and from there the update reaches the truth.
TEST(SecantPlusTowerSearch, TheSearchsEndLeadsTheUpdateOn) {
    const Fixture f;
    const Matrix15d P = PriorWithAlong(0.55);
    const TowerSearch s =
        SearchTowerShift(f.Predicted(2.0), P.block<3, 3>(0, 0), f.pts, {}, f.features, f.c);
    ASSERT_TRUE(s.shift.has_value());
    EXPECT_LT(s.shift->x(), -1.5);
    EXPECT_FALSE(s.ambiguous);
    const UpdateResult u = f.Update(f.Predicted(2.0), P);
    EXPECT_NEAR(u.x.p.x(), f.p_true.x(), 0.05);
}

TEST(SecantPlusTowerSearch, TheUpdateLandsOnTheTruthNotTheAlias) {
    const Fixture f;
    const UpdateResult u = f.Update(f.Predicted(2.9), PriorWithAlong(2.0));
    EXPECT_NEAR(u.x.p.x(), f.p_true.x(), 0.05);
    EXPECT_LT(std::sqrt(u.P(eskf::kP, eskf::kP)), 0.05);
    EXPECT_GT(u.tower_points, 100);
    // Without the search (the same start, a prior it deems within the IEKF's reach), the
    // point-to-plane update stays in the alias basin near the back face moved onto the front.
    const UpdateResult locked = f.Update(f.Predicted(2.9), PriorWithAlong(0.33));
    EXPECT_GT(std::abs(locked.x.p.x() - f.p_true.x()), 1.0);
}

}  // namespace
}  // namespace spanbench::localizer
