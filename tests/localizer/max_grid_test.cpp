// Cartographer's max grids against a brute-force maximum: seeded random grids, every level,
// every cell, including boxes that are not a multiple of the window.
#include "max_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "spanbench/worlds/random.hpp"

namespace spanbench::localizer {
namespace {

// max of level 0 over the cells [c, c + w) per axis inside the box.
std::uint8_t BruteMax(const std::vector<std::uint8_t>& g, const Eigen::Vector3i& size,
                      const Eigen::Vector3i& c, int w) {
    std::uint8_t m = 0;
    for (int z = c.z(); z < std::min(c.z() + w, size.z()); ++z)
        for (int y = c.y(); y < std::min(c.y() + w, size.y()); ++y)
            for (int x = c.x(); x < std::min(c.x() + w, size.x()); ++x)
                m = std::max(m, g[(std::size_t(z) * size.y() + y) * size.x() + x]);
    return m;
}

TEST(MaxGrid, EveryLevelEveryCellEqualsBruteForce) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        random::Stream rng(random::Key(seed, 31));
        const Eigen::Vector3i size(int(rng.Uniform(1, 20)), int(rng.Uniform(1, 14)),
                                   int(rng.Uniform(1, 11)));
        const int depth = int(seed % 5);
        std::vector<std::uint8_t> level0(std::size_t(size.prod()));
        // Sparse peaks over a low floor, as a blurred occupancy grid looks.
        for (auto& v : level0) {
            v = rng.Uniform() < 0.1 ? std::uint8_t(rng.Uniform(0, 256))
                                    : std::uint8_t(rng.Uniform(0, 8));
        }
        const auto levels = BuildMaxGrids(level0, size, depth);
        ASSERT_EQ(int(levels.size()), depth + 1);
        for (int d = 0; d <= depth; ++d) {
            ASSERT_EQ(levels[d].size(), level0.size());
            for (int z = 0; z < size.z(); ++z)
                for (int y = 0; y < size.y(); ++y)
                    for (int x = 0; x < size.x(); ++x) {
                        const std::size_t i = (std::size_t(z) * size.y() + y) * size.x() + x;
                        ASSERT_EQ(levels[d][i],
                                  BruteMax(level0, size, Eigen::Vector3i(x, y, z), 1 << d))
                            << "seed " << seed << " level " << d << " cell " << x << "," << y << ","
                            << z;
                    }
        }
    }
}

}  // namespace
}  // namespace spanbench::localizer
