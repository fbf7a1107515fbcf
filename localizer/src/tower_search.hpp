// secant_plus's tower acquisition. A lattice tower's faces repeat along the line a face width
// apart: entering a tower zone with metres of along-span uncertainty, point-to-plane ICP locks
// onto the face a width away (measured at 20 km/h: 3.2 m off with sigma 0.05 m, NEES ~90).
// So before the iterated update, when the prediction is wider than the plane association
// reaches, the posterior cost is searched along its widest direction for the update to start
// from (the IEKF's prior stays the prediction: only its linearisation point moves).
#pragma once

#include <optional>
#include <vector>

#include "iterated_update.hpp"

namespace spanbench::localizer {

struct TowerSearch {
    bool searched = false;
    /// The shift to start from; none when the prediction is best (or no search ran).
    std::optional<Eigen::Vector3d> shift;
    /// The scan does not say where along u the tower is, so its tower points must not update
    /// the filter (they would lock it onto a wrong basin): another basin or any candidate more
    /// than plane_radius_m from the best costs within plane_gate_chi2 of it (one face seen, a
    /// flat profile), or the best explains fewer than 10 points.
    bool ambiguous = false;
    int inliers = 0;  ///< points within their gate at the best shift
};

/// The shift s of the predicted position, along the widest eigenvector u of P_pos, minimising
/// s^2 / lambda_max(P_pos) + sum_i min(d_i^2 / v_i, chi2) over the scan points that a shift
/// within the search carries into a tower box (grown by plane_radius_m) and no wire explains
/// at the prediction (wire_of[i] >= 0; wire_of may be empty), d_i the distance of point i
/// (moved by s) to the nearest tower-cloud point, v_i its variance plus a quarter voxel
/// squared, chi2 = plane_gate_chi2. Candidates every plane_radius_m / 4 over +-sqrt(chi2)
/// sigma (at most 81). No search when sigma is below plane_radius_m / 3 (the IEKF's own reach)
/// or fewer than 10 points qualify.
TowerSearch SearchTowerShift(const NominalState& x_pred, const Eigen::Matrix3d& P_pos,
                             const std::vector<BodyPoint>& pts, const std::vector<int>& wire_of,
                             const MapFeatures& map, const WireAidConfig& c);

/// sigma_max(P_pos) > plane_radius_m / 3: the search would run.
bool TowerSearchWanted(const Eigen::Matrix3d& P_pos, const WireAidConfig& c);

}  // namespace spanbench::localizer
