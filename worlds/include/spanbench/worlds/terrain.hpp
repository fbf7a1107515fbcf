// Terrain heightfield: a regular grid, each cell split into two triangles along one diagonal.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "spanbench/worlds/recipe.hpp"

namespace spanbench::worlds {

struct Mesh;

struct Terrain {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< world xy of grid node (0, 0)
    double cell_m = 1.0;
    int nx = 0;             ///< nodes along x
    int ny = 0;             ///< nodes along y
    std::vector<double> z;  ///< node heights, row-major: z[iy * nx + ix]

    double Node(int ix, int iy) const { return z[static_cast<std::size_t>(iy) * nx + ix]; }
    /// Height of the triangulated surface at (x, y); clamped to the grid at the border.
    double Height(double x, double y) const;
    void AppendMesh(Mesh& mesh) const;
};

/// Seeded fractal value noise over [lo, hi] (xy).
Terrain GenerateTerrain(const TerrainRecipe& recipe, std::uint64_t seed, const Eigen::Vector2d& lo,
                        const Eigen::Vector2d& hi);

}  // namespace spanbench::worlds
