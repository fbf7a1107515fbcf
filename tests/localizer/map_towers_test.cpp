// Tower boxes and the paper tower cloud on lattice towers: four slanted legs and X bracing fill
// a tower column for a few metres only, so the columns form several groups (one box must hold
// them all), and where a grazing view leaves no ground cell around a tower, the ground at its
// feet (scan rings) must stay out of the tower cloud.
#include <gtest/gtest.h>

#include "corridor.hpp"
#include "spanbench/localizer/map_builder.hpp"

namespace spanbench::localizer {
namespace {

// A point every `step` metres from a to b, with 3 cm noise.
void AddLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double step, random::Stream& rng,
             test::Corridor* c) {
    const int n = int((b - a).norm() / step);
    for (int i = 0; i <= n; ++i) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / n) +
                                  0.03 * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal());
        c->points.push_back(p.cast<float>());
        c->is_wire.push_back(0);
    }
}

// Towers at y = 0, 400, 800 on flat ground z = 0: legs from (+-6, +-6) at the ground to
// (+-1.5, +-1.5) at 40 m, X bracing on each face every 8 m, cross-arms at 30 and 36 m; the
// conductors of test::MakeCorridor. Within 30 m of a tower the ground is seen only as scan
// rings (lines across the line, 2 m apart): no ground cell, as under a straight mapping flight.
test::Corridor LatticeCorridor(std::uint64_t seed) {
    test::Corridor c = test::MakeCorridor(seed);
    random::Stream rng(random::Key(seed, 78));
    std::vector<Eigen::Vector3f> keep;  // the conductors alone: towers and ground rebuilt here
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        if (c.is_wire[i]) keep.push_back(c.points[i]);
    }
    c.points = keep;
    c.is_wire.assign(keep.size(), 1);
    for (double y = -30; y <= 830; y += 1.0) {
        const double to_tower = std::min({std::abs(y), std::abs(y - 400), std::abs(y - 800)});
        if (to_tower <= 30.0 && std::fmod(y + 30.0, 2.0) != 0.0) continue;
        for (double x = -30; x <= 30; x += to_tower <= 30.0 ? 0.2 : 1.0) {
            const double z = 0.01 * y + 0.03 * rng.Normal();
            c.points.push_back(Eigen::Vector3f(float(x), float(y), float(z)));
            c.is_wire.push_back(0);
        }
    }
    for (double ty : {0.0, 400.0, 800.0}) {
        const double g = 0.01 * ty;
        const auto leg = [&](double sx, double sy, double z) {
            const double h = 6.0 - 4.5 * z / 40.0;  // half-width at height z
            return Eigen::Vector3d(sx * h, ty + sy * h, g + z);
        };
        const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
            AddLine(leg(sx[k], sy[k], 0), leg(sx[k], sy[k], 40), 0.1, rng, &c);
            const int j = (k + 1) % 4;
            for (double z = 0; z < 40; z += 8) {  // X bracing of the face k-j
                AddLine(leg(sx[k], sy[k], z), leg(sx[j], sy[j], z + 8), 0.1, rng, &c);
                AddLine(leg(sx[j], sy[j], z), leg(sx[k], sy[k], z + 8), 0.1, rng, &c);
            }
        }
        std::vector<Eigen::Vector3d> arms;
        test::AddBox({-8.5, ty - 0.5, g + 30}, {8.5, ty + 0.5, g + 31}, 800, rng, &arms);
        test::AddBox({-6.5, ty - 0.5, g + 36}, {6.5, ty + 0.5, g + 37}, 600, rng, &arms);
        for (const auto& p : arms) c.points.push_back(p.cast<float>()), c.is_wire.push_back(0);
    }
    return c;
}

TEST(MapTowers, ALatticeTowerIsOneBoxOverItsLegs) {
    const test::Corridor c = LatticeCorridor(3);
    MapBuildConfig paper;
    paper.content = MapContent::kPaper;
    const MapBuildResult r = BuildPriorMap(c.points, paper);
    ASSERT_EQ(r.map.tower_boxes.size(), 3u);
    for (const TowerBox& b : r.map.tower_boxes) {  // the feet at +-6 m, the top at 40 m
        const float ty = 0.5f * (b.min.y() + b.max.y());
        EXPECT_LE(b.min.x(), -6.0f) << ty;
        EXPECT_GE(b.max.x(), 6.0f) << ty;
        EXPECT_LE(b.min.y(), ty - 6.0f) << ty;
        EXPECT_GE(b.max.y(), ty + 6.0f) << ty;
        EXPECT_GT(b.max.z() - b.min.z(), 35.0f) << ty;
    }
    int low_legs = 0;  // the legs' lower halves, which a box over the body alone would crop
    for (const Eigen::Vector3f& p : r.map.towers)
        low_legs += std::abs(p.x()) > 4.0f && p.z() < 15.0f;
    EXPECT_GT(low_legs, 100);
}

TEST(MapTowers, TheGroundAtATowersFeetStaysOutOfThePaperCloud) {
    const test::Corridor c = LatticeCorridor(4);
    MapBuildConfig paper;
    paper.content = MapContent::kPaper;
    const MapBuildResult r = BuildPriorMap(c.points, paper);
    ASSERT_FALSE(r.map.towers.empty());
    int ground = 0;
    for (const Eigen::Vector3f& p : r.map.towers) ground += p.z() - 0.01f * p.y() < 0.3f;
    EXPECT_EQ(ground, 0);
}

}  // namespace
}  // namespace spanbench::localizer
