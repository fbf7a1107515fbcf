// lio's scan update: FAST-LIO2's iterated error-state Kalman filter (Xu et al. 2022, Sec.
// IV-C, eq. (18)-(20)) on the 15 error states of eskf.hpp, with point-to-plane residuals
// against the prior map's cloud.
#pragma once

#include <vector>

#include "eskf.hpp"
#include "lio_map.hpp"

namespace spanbench::localizer {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A scan point in the IMU (body) frame at the update's time, and its own noise.
struct LioPoint {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double variance = 0.0;  ///< [m^2] range noise plus the beam's footprint
};

/// Range noise plus the footprint of the beam at range_m.
double LioPointVariance(const LioMatchConfig& config, double range_m);

struct LioUpdateConfig {
    const LioMatchConfig& measurement;
    int max_iterations;
    double convergence_m, convergence_rad;
};

struct LioUpdateResult {
    NominalState x;
    Matrix15d P = Matrix15d::Zero();
    Matrix6d information = Matrix6d::Zero();  ///< H^T W H over (dp, dtheta), last iteration
    int matched = 0;                          ///< residuals in the last iteration
    int searches = 0;                         ///< nearest-neighbour passes over the scan
    int iterations = 0;
};

/// The iterated update. Each iteration linearises r_i = n_i . (R p_i + t) + d_i at the current
/// estimate and solves (P^-1 + H^T W H) dx = H^T W H dx_j - H^T W r in information form (the
/// prior stays x_pred, P_pred). Planes are searched at the first iteration and again after each
/// converged step; the update ends after the second converged step or max_iterations (a last
/// search is forced before the final iteration when none converged), as FAST-LIO2's
/// esekfom::update_iterated_dyn_share_modified. Gates: chi^2 on each residual's predicted
/// variance (prior pose covariance plus noise); Huber weights.
LioUpdateResult LioUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                          const std::vector<LioPoint>& points, const LioMap& map,
                          const LioUpdateConfig& config);

/// A linear Kalman update z = H dx + v, v ~ N(0, R) of the error state (Joseph form):
/// the start hold's zero velocity and zero rate.
template <int M>
void LinearUpdate(const Eigen::Matrix<double, M, 15>& H, const Eigen::Matrix<double, M, 1>& z,
                  const Eigen::Matrix<double, M, M>& R, NominalState* x, Matrix15d* P) {
    const Eigen::Matrix<double, M, M> S = H * *P * H.transpose() + R;
    const Eigen::Matrix<double, 15, M> K = *P * H.transpose() * S.inverse();
    *x = x->Plus(K * z);
    const Matrix15d IKH = Matrix15d::Identity() - K * H;
    *P = IKH * *P * IKH.transpose() + K * R * K.transpose();
    *P = 0.5 * (*P + P->transpose());
}

}  // namespace spanbench::localizer
