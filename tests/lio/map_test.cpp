// lio's map: the voxel-hash k-nearest search against brute force, and FAST-LIO2's plane test
// on analytic neighbourhoods.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lio_map.hpp"

namespace spanbench::localizer {
namespace {

TEST(LioKnn, EqualsBruteForceOnRandomClouds) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-6.0f, 6.0f);
    std::vector<Eigen::Vector3f> cloud(3000);
    for (auto& p : cloud) p = {u(rng), u(rng), 0.3f * u(rng)};
    for (double cell : {0.4, 1.1, 3.0}) {
        const KnnHash knn(cloud, cell);
        std::vector<int> idx;
        std::vector<float> d2;
        for (int q = 0; q < 300; ++q) {
            const Eigen::Vector3f p(1.2f * u(rng), 1.2f * u(rng), u(rng));
            const double max_d = 0.5 + (q % 4);
            const int k = 1 + q % 7;
            const int n = knn.Nearest(p, k, max_d, &idx, &d2);
            // The oracle: every point, sorted by (distance, position in the hash's order).
            std::vector<std::pair<float, int>> all;
            for (std::size_t j = 0; j < knn.size(); ++j) {
                const float dd = (knn.points()[j] - p).squaredNorm();
                if (dd <= float(max_d * max_d)) all.push_back({dd, int(j)});
            }
            std::sort(all.begin(), all.end());
            ASSERT_EQ(n, std::min<int>(k, int(all.size()))) << cell << " " << q;
            for (int i = 0; i < n; ++i) {
                EXPECT_EQ(idx[i], all[i].second) << cell << " " << q << " " << i;
                EXPECT_EQ(d2[i], all[i].first);
            }
        }
    }
}

// Five points on the plane 0.6 x - 0.8 z = 2 (n = (0.6, 0, -0.8), d = -2): a cross 0.5 m wide,
// each moved off the plane by its offset.
std::vector<Eigen::Vector3d> OnPlane(const std::vector<double>& offsets) {
    const Eigen::Vector3d n(0.6, 0.0, -0.8), a(0.8, 0.0, 0.6), b(0.0, 1.0, 0.0);
    const double in[5][2] = {{0, 0}, {0.5, 0}, {-0.5, 0}, {0, 0.5}, {0, -0.5}};
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 5; ++i)
        pts.push_back(2.0 * n + in[i][0] * a + in[i][1] * b + offsets[i] * n);
    return pts;
}

TEST(LioPlane, FitsAnalyticPlaneExactly) {
    MapPlane pl;
    ASSERT_TRUE(FitPlane(OnPlane({0, 0, 0, 0, 0}), 0.1, Eigen::Vector3d(5, 0, 0), &pl));
    EXPECT_FALSE(pl.line);
    const double sign = pl.n.x() > 0 ? 1.0 : -1.0;
    EXPECT_NEAR((sign * pl.n - Eigen::Vector3d(0.6, 0.0, -0.8)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(sign * pl.d, -2.0, 1e-9);
    EXPECT_NEAR(pl.variance, 0.0, 1e-12);
    // A point 0.3 m off the plane along its normal is 0.3 m away.
    const Eigen::Vector3d q = 2.3 * Eigen::Vector3d(0.6, 0.0, -0.8);
    EXPECT_NEAR(std::abs(pl.Distance(q)), 0.3, 1e-9);
}

TEST(LioPlane, RefusesANeighbourBeyondTheTolerance) {
    MapPlane pl;
    // The cross's centre moved off by delta: no tilt helps, the plane moves by delta / 5 and
    // leaves the centre 0.8 delta off. 0.25 m: 0.2 m, refused.
    EXPECT_FALSE(FitPlane(OnPlane({0.25, 0, 0, 0, 0}), 0.1, Eigen::Vector3d::Zero(), &pl));
    // 0.1 m: 0.08 m, kept, with variance (0.08^2 + 4 * 0.02^2) / (5 - 3) = 0.004 m^2.
    ASSERT_TRUE(FitPlane(OnPlane({0.1, 0, 0, 0, 0}), 0.1, Eigen::Vector3d::Zero(), &pl));
    EXPECT_NEAR(pl.variance, 0.004, 1e-12);
    // Fewer than three points make no plane.
    EXPECT_FALSE(FitPlane({{0, 0, 0}, {1, 0, 0}}, 0.1, Eigen::Vector3d::Zero(), &pl));
}

TEST(LioPlane, ALineGivesThePlaneThroughItFacingTheQuery) {
    // A wire's samples along x at y = 2, z = 10, within 1 cm of the line.
    std::vector<Eigen::Vector3d> line;
    for (int i = 0; i < 5; ++i) line.push_back({0.5 * i, 2.0 + 0.01 * (i % 2), 10.0});
    MapPlane pl;
    const Eigen::Vector3d q(1.0, 2.3, 10.4);  // 0.5 m from the line
    ASSERT_TRUE(FitPlane(line, 0.1, q, &pl));
    EXPECT_TRUE(pl.line);
    EXPECT_NEAR(pl.Distance(q), 0.5, 0.01);
    EXPECT_NEAR(pl.n.x(), 0.0, 1e-3);  // across the line
}

TEST(LioMapCloud, PlaneAtFindsTheGroundAndNothingInTheAir) {
    std::vector<Eigen::Vector3f> ground;
    for (int i = -20; i <= 20; ++i) {
        for (int j = -20; j <= 20; ++j) ground.push_back({0.5f * i, 0.5f * j, 0.0f});
    }
    LioMatchConfig c;
    const LioMap map(ground, c);
    MapPlane pl;
    ASSERT_TRUE(map.PlaneAt({1.1, -2.3, 0.4}, &pl));
    EXPECT_NEAR(std::abs(pl.n.z()), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(pl.Distance({1.1, -2.3, 0.4})), 0.4, 1e-9);
    EXPECT_FALSE(map.PlaneAt({0.0, 0.0, 3.0}, &pl));  // beyond max_neighbour_distance_m
}

}  // namespace
}  // namespace spanbench::localizer
