// Sub-cell refinement of the lattice optimum: Gauss-Newton steps over (x, y, z, yaw) on the
// Gaussian-weighted point-to-nearest-reference cost that the blurred likelihood grid samples
// (the grid itself is piecewise linear between cell centres, so its optimum sticks to the cell
// phase of planar structure such as the ground).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "spatial_hash.hpp"

namespace spanbench::localizer {

/// The reference the refinement pulls towards: points (in the hash) and, per point, the
/// residual projector (empty: point-to-point).
struct RefineReference {
    const SpatialHash& hash;
    const std::vector<Eigen::Vector3f>& points;
    const std::vector<Eigen::Matrix3f>& projectors;
};

struct RefineParams {
    double sigma_m = 0.4;      ///< the likelihood's blur: Welsch scale, search radius 3 sigma
    double max_shift_m = 0.4;  ///< farther from the start pose on any axis: keep the start
    double max_yaw_rad = 0.0;  ///< larger yaw change: keep the start
    bool refine_yaw = true;
    /// Motion prior: prior_per_m2 * |t - t_prior|^2 in normalized-score units; near the optimum
    /// a point loses |e|^2 / (2 sigma^2) of its normalized score.
    Eigen::Vector3d t_prior = Eigen::Vector3d::Zero();
    double prior_per_m2 = 0.0;
};

/// Up to six Gauss-Newton steps from T0 on the scan (sensor frame); T0 when the result moved
/// beyond the bounds of `params`.
Eigen::Isometry3d Refine(const RefineReference& ref, const std::vector<Eigen::Vector3f>& scan,
                         const Eigen::Isometry3d& T0, const RefineParams& params);

}  // namespace spanbench::localizer
