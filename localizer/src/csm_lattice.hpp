// The search lattice of the correlative matcher over (x, y, z, yaw) offsets from the guess, the
// motion prior's integer penalties on it (Olson 2009), and the packed (score, index) key by
// which the exhaustive and the branch-and-bound search compare candidates identically.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "likelihood_grid.hpp"
#include "spanbench/localizer/csm.hpp"

namespace spanbench::localizer {

/// Packs (score >= 0, index) so that a larger key is better: higher score, then smaller index.
struct KeyCodec {
    int index_bits = 40;
    std::uint64_t mask() const { return (std::uint64_t(1) << index_bits) - 1; }
    std::uint64_t operator()(std::int64_t score, std::int64_t index) const {
        return (std::uint64_t(score) << index_bits) | (mask() - std::uint64_t(index));
    }
    std::int64_t Score(std::uint64_t key) const { return std::int64_t(key >> index_bits); }
    std::int64_t Index(std::uint64_t key) const { return std::int64_t(mask() - (key & mask())); }
};

/// A candidate: yaw step j, cell shifts (dx, dy, dz).
struct LatticeOffset {
    int j = 0, dx = 0, dy = 0, dz = 0;
};

struct Lattice {
    int n_yaw = 0, wx = 0, wz = 0;  ///< half-widths in steps
    double yaw_step = 0.0;          ///< [rad]
    double score_unit = 0.0;        ///< 255 per scan point: a normalized score of 1
    // Motion prior: integer penalty per axis offset (index offset + half-width), and the
    // largest total penalty, added back so that every prior-weighted score stays >= 0.
    std::vector<std::int64_t> pen_xy, pen_z, pen_yaw;
    std::int64_t pen_max = 0;
    KeyCodec key;

    int nx() const { return 2 * wx + 1; }
    int nz() const { return 2 * wz + 1; }
    std::int64_t Count() const { return std::int64_t(2 * n_yaw + 1) * nx() * nx() * nz(); }
    std::int64_t Index(int j, int dx, int dy, int dz) const {
        return ((std::int64_t(j + n_yaw) * nx() + (dx + wx)) * nx() + (dy + wx)) * nz() + (dz + wz);
    }
    LatticeOffset Offset(std::int64_t index) const;
    /// pen_max less the smallest penalty over the box [d, d + size) (clipped to the window).
    std::int64_t Prior(int j, int dx, int dy, int dz, int size) const {
        const auto nearest = [size](int lo, int w) {
            return std::max(lo, std::min(0, std::min(lo + size - 1, w)));
        };
        return pen_max - pen_yaw[j + n_yaw] - pen_xy[nearest(dx, wx) + wx] -
               pen_xy[nearest(dy, wx) + wx] - pen_z[nearest(dz, wz) + wz];
    }
};

/// The lattice for `scan` (the search points, sensor frame) on cells of `resolution_m`; the
/// yaw step moves the farthest point by one cell unless the config fixes it. Empty when the
/// window or the prior is too large to pack keys exactly.
std::optional<Lattice> MakeLattice(const CsmConfig& config, double resolution_m,
                                   const std::vector<Eigen::Vector3f>& scan);

/// Scan cells for one yaw: the scan rotated by Rz(yaw) R_guess, shifted by t_guess.
std::vector<Eigen::Vector3i> CellsAtYaw(const LikelihoodGrid& g,
                                        const std::vector<Eigen::Vector3f>& scan,
                                        const Eigen::Isometry3d& T_guess, double yaw);

/// Sum of the level's (max) likelihoods over the cells shifted by (dx, dy, dz).
inline std::int64_t Score(const LikelihoodGrid& g, const std::vector<Eigen::Vector3i>& cells,
                          int level, int dx, int dy, int dz) {
    std::int64_t s = 0;
    for (const auto& c : cells) s += g.At(level, c.x() + dx, c.y() + dy, c.z() + dz);
    return s;
}

}  // namespace spanbench::localizer
