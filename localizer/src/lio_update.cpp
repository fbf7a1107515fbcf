// lio's iterated error-state update (FAST-LIO2's IEKF) with point-to-plane residuals.
#include "lio_update.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "wire_residuals.hpp"

namespace spanbench::localizer {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

double Huber(double e, double k) { return e <= k ? 1.0 : k / e; }

// The pose information and its right-hand side, put into the 15 error states.
void Embed(const Matrix6d& A, const Vector6d& b, Matrix15d* M, Vector15d* v) {
    M->setZero();
    v->setZero();
    const int at[2] = {eskf::kP, eskf::kTheta};
    for (int u = 0; u < 2; ++u) {
        v->segment<3>(at[u]) = b.segment<3>(3 * u);
        for (int w = 0; w < 2; ++w) M->block<3, 3>(at[u], at[w]) = A.block<3, 3>(3 * u, 3 * w);
    }
}

}  // namespace

double LioPointVariance(const LioMatchConfig& c, double range_m) {
    const double footprint = 0.5 * c.beam_divergence_mrad * 1e-3 * range_m;
    return c.range_noise_sigma_m * c.range_noise_sigma_m + footprint * footprint;
}

LioUpdateResult LioUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                          const std::vector<LioPoint>& pts, const LioMap& map,
                          const LioUpdateConfig& config) {
    const LioMatchConfig& c = config.measurement;
    const Matrix6d P_pose = PoseBlock(P_pred);
    // Each point's predicted world covariance at the prediction, for the gates.
    std::vector<Eigen::Matrix3d> S_points(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Matrix<double, 3, 6> J = PointPoseJacobian(x_pred.R, pts[i].p);
        S_points[i] = J * P_pose * J.transpose();
    }
    const Matrix15d P_inv = P_pred.ldlt().solve(Matrix15d::Identity());
    LioUpdateResult out;
    out.x = x_pred;
    out.P = P_pred;
    std::vector<MapPlane> planes(pts.size());
    std::vector<char> has(pts.size(), 0);
    NominalState x = x_pred;  // the linearisation point; the prior stays x_pred
    bool search = true;
    int converged = 0;
    bool updated = false;
    Eigen::LDLT<Matrix15d> posterior;
    for (int it = 0; it < config.max_iterations; ++it) {
        if (search) {
            for (std::size_t i = 0; i < pts.size(); ++i) {
                has[i] = map.PlaneAt(x.R * pts[i].p + x.p, &planes[i]);
            }
            ++out.searches;
            search = false;
        }
        Matrix6d A = Matrix6d::Zero();
        Vector6d b = Vector6d::Zero();
        int matched = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (!has[i]) continue;
            const MapPlane& pl = planes[i];
            const double r = pl.Distance(x.R * pts[i].p + x.p);
            const double noise = pts[i].variance + pl.variance + c.map_sigma_m * c.map_sigma_m;
            const double S = pl.n.dot(S_points[i] * pl.n) + noise;
            if (r * r > c.gate_chi2 * S) continue;
            const Eigen::Matrix<double, 1, 6> H =
                pl.n.transpose() * PointPoseJacobian(x.R, pts[i].p);
            const double w = Huber(std::abs(r) / std::sqrt(noise), c.huber_k) / noise;
            A.noalias() += w * H.transpose() * H;
            b.noalias() += w * H.transpose() * r;
            ++matched;
        }
        out.matched = matched;
        out.iterations = it + 1;
        if (matched == 0) break;
        // FAST-LIO2 eq. (18) in information form: (P^-1 + M) dx = M dx_j - b.
        Matrix15d M;
        Vector15d bb;
        Embed(A, b, &M, &bb);
        const Vector15d dx_j = x_pred.Minus(x);
        posterior.compute(P_inv + M);
        const NominalState x_next = x_pred.Plus(posterior.solve(M * dx_j - bb));
        const Vector15d step = x.Minus(x_next);
        x = x_next;
        out.x = x;
        out.information = A;
        updated = true;
        if (step.segment<3>(eskf::kP).norm() < config.convergence_m &&
            step.segment<3>(eskf::kTheta).norm() < config.convergence_rad) {
            ++converged;
            search = true;  // converged on these planes: search again at the estimate
        }
        if (converged == 0 && it == config.max_iterations - 2) search = true;
        if (converged > 1) break;
    }
    if (updated) {
        out.P = posterior.solve(Matrix15d::Identity());
        out.P = 0.5 * (out.P + out.P.transpose());
    }
    return out;
}

}  // namespace spanbench::localizer
