#include "spanbench/worlds/terrain.hpp"

#include <algorithm>
#include <cmath>

#include "spanbench/worlds/random.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::worlds {
namespace {

// Lattice value in [-1, 1], a pure function of (seed, octave, ix, iy).
double LatticeValue(std::uint64_t seed, int octave, long ix, long iy) {
    random::Stream s(random::Key(seed, 0x7e44a1full, static_cast<std::uint64_t>(octave),
                                 static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy)));
    return 2.0 * s.Uniform() - 1.0;
}

double SmoothStep(double t) { return t * t * (3.0 - 2.0 * t); }

double ValueNoise(std::uint64_t seed, int octave, double x, double y) {
    const double fx = std::floor(x), fy = std::floor(y);
    const long ix = static_cast<long>(fx), iy = static_cast<long>(fy);
    const double tx = SmoothStep(x - fx), ty = SmoothStep(y - fy);
    const double v00 = LatticeValue(seed, octave, ix, iy);
    const double v10 = LatticeValue(seed, octave, ix + 1, iy);
    const double v01 = LatticeValue(seed, octave, ix, iy + 1);
    const double v11 = LatticeValue(seed, octave, ix + 1, iy + 1);
    const double a = v00 + tx * (v10 - v00);
    const double b = v01 + tx * (v11 - v01);
    return a + ty * (b - a);
}

}  // namespace

double Terrain::Height(double x, double y) const {
    double gx = (x - origin.x()) / cell_m;
    double gy = (y - origin.y()) / cell_m;
    gx = std::clamp(gx, 0.0, static_cast<double>(nx - 1));
    gy = std::clamp(gy, 0.0, static_cast<double>(ny - 1));
    const int ix = std::min(static_cast<int>(gx), nx - 2);
    const int iy = std::min(static_cast<int>(gy), ny - 2);
    const double fx = gx - ix, fy = gy - iy;
    const double z00 = Node(ix, iy), z10 = Node(ix + 1, iy);
    const double z01 = Node(ix, iy + 1), z11 = Node(ix + 1, iy + 1);
    // The same split as AppendMesh: triangles (00, 10, 11) and (00, 11, 01).
    if (fx >= fy) return z00 + fx * (z10 - z00) + fy * (z11 - z10);
    return z00 + fy * (z01 - z00) + fx * (z11 - z01);
}

void Terrain::AppendMesh(Mesh& mesh) const {
    const std::size_t first = mesh.vertices.size();
    for (int iy = 0; iy < ny; ++iy) {
        for (int ix = 0; ix < nx; ++ix) {
            mesh.AddVertex({origin.x() + ix * cell_m, origin.y() + iy * cell_m, Node(ix, iy)});
        }
    }
    auto id = [&](int ix, int iy) { return first + static_cast<std::size_t>(iy) * nx + ix; };
    for (int iy = 0; iy + 1 < ny; ++iy) {
        for (int ix = 0; ix + 1 < nx; ++ix) {
            mesh.AddTriangle(id(ix, iy), id(ix + 1, iy), id(ix + 1, iy + 1), Label::kTerrain, -1);
            mesh.AddTriangle(id(ix, iy), id(ix + 1, iy + 1), id(ix, iy + 1), Label::kTerrain, -1);
        }
    }
}

Terrain GenerateTerrain(const TerrainRecipe& recipe, std::uint64_t seed, const Eigen::Vector2d& lo,
                        const Eigen::Vector2d& hi) {
    Terrain t;
    t.cell_m = recipe.cell_m;
    t.origin = (lo.array() / t.cell_m).floor().matrix() * t.cell_m;
    t.nx = static_cast<int>(std::ceil((hi.x() - t.origin.x()) / t.cell_m)) + 1;
    t.ny = static_cast<int>(std::ceil((hi.y() - t.origin.y()) / t.cell_m)) + 1;
    t.nx = std::max(t.nx, 2);
    t.ny = std::max(t.ny, 2);
    t.z.resize(static_cast<std::size_t>(t.nx) * t.ny);
    // Fractal (fBm) value noise: octave o has wavelength λ/2^o and amplitude A·p^o.
    double norm = 0.0;
    for (int o = 0; o < recipe.octaves; ++o) norm += std::pow(recipe.persistence, o);
    for (int iy = 0; iy < t.ny; ++iy) {
        for (int ix = 0; ix < t.nx; ++ix) {
            const double x = t.origin.x() + ix * t.cell_m;
            const double y = t.origin.y() + iy * t.cell_m;
            double h = 0.0;
            for (int o = 0; o < recipe.octaves; ++o) {
                const double wl = recipe.wavelength_m / std::pow(2.0, o);
                h += std::pow(recipe.persistence, o) * ValueNoise(seed, o, x / wl, y / wl);
            }
            t.z[static_cast<std::size_t>(iy) * t.nx + ix] =
                recipe.base_height_m + recipe.amplitude_m * h / norm;
        }
    }
    return t;
}

}  // namespace spanbench::worlds
