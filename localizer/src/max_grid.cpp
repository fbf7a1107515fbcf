// Max grids by doubling windows: level d is level d-1 maxed with itself shifted by 2^(d-1)
// along each axis in turn.
#include "max_grid.hpp"

#include <algorithm>

namespace spanbench::localizer {
namespace {

// In place: v(c) = max(v(c), v(c + h e_axis)); forward order reads only unmodified cells.
void MaxShift(std::vector<std::uint8_t>& v, const Eigen::Vector3i& size, int axis, int h) {
    const int nx = size.x(), ny = size.y(), nz = size.z();
    const auto row = [&](int y, int z) { return v.data() + (std::size_t(z) * ny + y) * nx; };
    for (int z = 0; z < nz; ++z) {
        for (int y = 0; y < ny; ++y) {
            std::uint8_t* a = row(y, z);
            if (axis == 0) {
                for (int x = 0; x + h < nx; ++x) a[x] = std::max(a[x], a[x + h]);
                continue;
            }
            if (axis == 1 && y + h >= ny) continue;
            if (axis == 2 && z + h >= nz) continue;
            const std::uint8_t* b = axis == 1 ? row(y + h, z) : row(y, z + h);
            for (int x = 0; x < nx; ++x) a[x] = std::max(a[x], b[x]);
        }
    }
}

}  // namespace

std::vector<std::vector<std::uint8_t>> BuildMaxGrids(std::vector<std::uint8_t> level0,
                                                     const Eigen::Vector3i& size, int depth) {
    std::vector<std::vector<std::uint8_t>> levels(depth + 1);
    levels[0] = std::move(level0);
    for (int d = 1; d <= depth; ++d) {
        levels[d] = levels[d - 1];
        const int h = 1 << (d - 1);  // window 2^(d-1) doubled to 2^d
        for (int axis = 0; axis < 3; ++axis) MaxShift(levels[d], size, axis, h);
    }
    return levels;
}

}  // namespace spanbench::localizer
