// secant_plus's level planes: ground sloping 5 deg (the cloud outside any tower box) gives the
// height and, as fitted, also horizontal information (its slope times the vertical one), which
// turns any vertical error into a horizontal one over the slope. Level planes
// (level_plane_deg) and the cloud outside the boxes (cloud_height_only) give the height only.
#include <gtest/gtest.h>

#include <cmath>

#include "iterated_update.hpp"

namespace spanbench::localizer {
namespace {

struct Ground {
    PriorMap map;
    std::vector<BodyPoint> pts;
    Eigen::Vector3d p_true{0.0, 0.0, 20.0};
    explicit Ground(double slope_deg = 5.0) {
        const double kSlope = std::tan(slope_deg * M_PI / 180.0);
        map.content = MapContent::kFull;
        map.voxel_m = 0.3f;
        for (float x = -30.0f; x <= 30.0f; x += 0.3f) {
            for (float y = -30.0f; y <= 30.0f; y += 0.3f) {
                map.towers.emplace_back(x, y, float(kSlope * x));
            }
        }
        for (std::size_t i = 0; i < map.towers.size(); i += 7) {
            const Eigen::Vector3d w = map.towers[i].cast<double>();
            if ((w - p_true).norm() < 25.0) pts.push_back({w - p_true, 0.03 * 0.03});
        }
    }
    // The update from the true position with a prior of 1 m horizontally and 0.1 m vertically.
    UpdateResult Update(const WireAidConfig& c, int min_points = 100) const {
        const MapFeatures features(map, c);
        NominalState x;
        x.p = p_true;
        Matrix15d P = Matrix15d::Identity() * 1e-6;
        P.block<3, 3>(eskf::kP, eskf::kP) = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
        const ShapeStates none = ShapeStates::Prior(features, c, 0);
        const UpdateResult u =
            IteratedUpdate(x, P, Matrix15Xd(15, 0), none, pts, features, {c, 5, 1e-4, 1e-5});
        EXPECT_GE(u.tower_points, min_points);
        return u;
    }
    // The posterior sigma along x (up the slope) and z.
    Eigen::Vector2d Sigmas(const WireAidConfig& c) const {
        const UpdateResult u = Update(c);
        return {std::sqrt(u.P(eskf::kP, eskf::kP)), std::sqrt(u.P(eskf::kP + 2, eskf::kP + 2))};
    }
};

WireAidConfig Config(bool height_only, double level_deg) {
    WireAidConfig c;
    c.map_error_persists = false;
    c.cloud_height_only = height_only;
    c.level_plane_deg = level_deg;
    return c;
}

TEST(SecantPlusLevelPlanes, GentleGroundGivesTheHeightOnly) {
    const Ground g;
    const Eigen::Vector2d as_fitted = g.Sigmas(Config(false, 0.0));
    EXPECT_LT(as_fitted(0), 0.9);  // the slope alone pins x (0.77 m from 1 m here)
    for (const WireAidConfig& c : {Config(true, 0.0), Config(false, 10.0)}) {
        const Eigen::Vector2d s = g.Sigmas(c);
        EXPECT_NEAR(s(0), 1.0, 1e-3);  // nothing learnt along the slope
        EXPECT_LT(s(1), 0.05);         // the height as before
    }
}

// The height-only residual is the point's height above the plane where it stands: zero at the
// truth on sloping ground, noise-free points. A guard against a biased height, not a test that
// tells the earlier centroid form apart: its offsets, symmetric about each patch's centroid,
// average out here (the default world's flight and shape tests measured that difference).
TEST(SecantPlusLevelPlanes, HeightAboveASlopeIsZeroAtTheTruth) {
    Ground g;
    for (BodyPoint& b : g.pts) b.variance = 1e-6;
    const int all = g.Update(Config(false, 0.0)).tower_points;  // every point fits its plane
    for (const WireAidConfig& c : {Config(true, 0.0), Config(false, 10.0)}) {
        const UpdateResult u = g.Update(c);
        EXPECT_EQ(u.tower_points, all);  // none gated out: every residual is zero
        EXPECT_NEAR(u.x.p.z(), g.p_true.z(), 2e-3);
        EXPECT_NEAR(u.x.p.x(), g.p_true.x(), 1e-6);  // no horizontal information to move it
    }
}

// Of the cloud outside the boxes only level planes give the height: on 30 deg ground its height
// would answer the horizontal error (here 1 m) more than the vertical one.
TEST(SecantPlusLevelPlanes, SteepGroundOfTheCloudGivesNothing) {
    const Ground steep(30.0);
    EXPECT_EQ(steep.Update(Config(true, 10.0), 0).tower_points, 0);
    EXPECT_GT(steep.Update(Config(false, 10.0)).tower_points, 100);  // as fitted: its normal
}

}  // namespace
}  // namespace spanbench::localizer
