// The iterated error-state update of secant_plus.
#include "iterated_update.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace spanbench::localizer {
namespace {

using Matrix26d = Eigen::Matrix<double, 2, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Normal equations over the pose columns (dp, dtheta).
struct Normal {
    Matrix6d A = Matrix6d::Zero();
    Vector6d b = Vector6d::Zero();  // H^T W z
    int wires = 0, towers = 0;
};

// Residuals that share one map error: r_i = H_i dx + N_i m + e_i, m ~ N(0, sigma^2 I) a common
// 3-D offset of the map feature (a wire's curve, the tower cloud), e_i independent. The group's
// information follows from the Woodbury identity on D + N sigma^2 N^T, so the points of one
// wire cannot average its map error away.
class Group {
  public:
    explicit Group(double sigma_m) : sigma2_(sigma_m * sigma_m) {}
    void Add(const Eigen::MatrixXd& H, const Eigen::MatrixXd& N, const Eigen::VectorXd& r,
             const Eigen::MatrixXd& W) {
        HH_ += H.transpose() * W * H;
        NH_ += N.transpose() * W * H;
        NN_ += N.transpose() * W * N;
        Hr_ += H.transpose() * W * r;
        Nr_ += N.transpose() * W * r;
        ++count_;
    }
    void AddTo(Normal* n) const {
        if (count_ == 0) return;
        if (!(sigma2_ > 0.0)) {
            n->A += HH_;
            n->b += Hr_;
            return;
        }
        const Eigen::Matrix3d C = Eigen::Matrix3d::Identity() / sigma2_ + NN_;
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(C);
        n->A += HH_ - NH_.transpose() * ldlt.solve(NH_);
        n->b += Hr_ - NH_.transpose() * ldlt.solve(Nr_);
    }

  private:
    double sigma2_;
    Matrix6d HH_ = Matrix6d::Zero();
    Eigen::Matrix<double, 3, 6> NH_ = Eigen::Matrix<double, 3, 6>::Zero();
    Eigen::Matrix3d NN_ = Eigen::Matrix3d::Zero();
    Vector6d Hr_ = Vector6d::Zero();
    Eigen::Vector3d Nr_ = Eigen::Vector3d::Zero();
    int count_ = 0;
};

// Huber weight on the whitened residual norm.
double Huber(double e, double k) { return e <= k ? 1.0 : k / e; }

// The best gated wire for one point: its residual, Jacobian and noise.
bool MatchWire(const MapFeatures& map, const WireAidConfig& c, const Eigen::Vector3d& p_w,
               const Eigen::Matrix3d& S_point, double point_var, Eigen::Vector2d* r,
               Eigen::Matrix<double, 2, 3>* J, Eigen::Matrix2d* noise, int* wire) {
    double best = c.wire_gate_chi2;
    bool found = false;
    for (std::size_t k = 0; k < map.wires.size(); ++k) {
        const WireCurve& w = map.wires[k];
        CurveResidual res;
        if (!PointToCurve(w, p_w, c.wire_end_margin_m, &res)) continue;
        if (res.r.cwiseAbs().maxCoeff() > 30.0) continue;  // far: skip the 2x2 solve
        const Eigen::Matrix2d Rn = res.J * res.J.transpose() * point_var +
                                   Eigen::Matrix2d::Identity() * w.fit_error_m() * w.fit_error_m();
        const Eigen::Matrix2d S = res.J * S_point * res.J.transpose() + Rn;
        const double m = res.r.dot(S.ldlt().solve(res.r));  // Mahalanobis on the prediction
        if (m < best) {
            best = m;
            found = true;
            *r = res.r;
            *J = res.J;
            *noise = Rn;
            *wire = int(k);
        }
    }
    return found;
}

// One robustly weighted residual with map Jacobian N = dr/d(map offset) = -dr/dp.
void AddResidual(Group* g, const Eigen::MatrixXd& H, const Eigen::MatrixXd& N,
                 const Eigen::VectorXd& r, const Eigen::MatrixXd& noise, double huber_k) {
    const Eigen::MatrixXd W = noise.inverse();
    const double e = std::sqrt(std::max(0.0, r.dot(W * r)));
    g->Add(H, N, r, Huber(e, huber_k) * W);
}

Normal Assemble(const NominalState& x, const std::vector<BodyPoint>& pts,
                const std::vector<Eigen::Matrix3d>& S_points, const MapFeatures& map,
                const WireAidConfig& c) {
    Normal n;
    std::vector<int> wire_hits;
    std::vector<Eigen::Vector2d> rs(pts.size());
    std::vector<Eigen::Matrix<double, 2, 3>> Js(pts.size());
    std::vector<Eigen::Matrix2d> noises(pts.size());
    std::vector<int> wire_of(pts.size(), -1);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Vector3d p_w = x.R * pts[i].p + x.p;
        if (MatchWire(map, c, p_w, S_points[i], pts[i].variance, &rs[i], &Js[i], &noises[i],
                      &wire_of[i])) {
            wire_hits.push_back(int(i));
        }
    }
    // Point budget: evenly thinned; one map-error group per wire.
    std::vector<Group> wires(map.wires.size(), Group(c.map_sigma_m));
    const std::size_t nw = std::min<std::size_t>(wire_hits.size(), c.max_wire_points);
    for (std::size_t k = 0; k < nw; ++k) {
        const int i = wire_hits[k * wire_hits.size() / std::max<std::size_t>(nw, 1)];
        const Matrix26d H = Js[i] * PointPoseJacobian(x.R, pts[i].p);
        AddResidual(&wires[wire_of[i]], H, -Js[i], rs[i], noises[i], c.huber_k);
        ++n.wires;
    }
    for (const Group& g : wires) g.AddTo(&n);
    if (map.planes.empty() || c.max_tower_points == 0) return n;
    Group towers(c.map_sigma_m);
    const std::size_t stride = std::max<std::size_t>(1, pts.size() / c.max_tower_points);
    for (std::size_t s = 0; s < stride && n.towers < c.max_tower_points; ++s) {
        for (std::size_t i = s; i < pts.size() && n.towers < c.max_tower_points; i += stride) {
            if (wire_of[i] >= 0) continue;
            const Eigen::Vector3d p_w = x.R * pts[i].p + x.p;
            LocalPlane pl;
            if (!map.planes.PlaneAt(p_w, &pl)) continue;
            const double r = pl.n.dot(p_w - pl.c);
            const double noise = pts[i].variance + pl.variance;
            const double S = pl.n.dot(S_points[i] * pl.n) + noise;
            if (r * r > c.plane_gate_chi2 * S) continue;
            const Eigen::Matrix<double, 1, 6> H =
                pl.n.transpose() * PointPoseJacobian(x.R, pts[i].p);
            AddResidual(&towers, H, -pl.n.transpose(), Eigen::Matrix<double, 1, 1>(r),
                        Eigen::Matrix<double, 1, 1>(noise), c.huber_k);
            ++n.towers;
        }
    }
    towers.AddTo(&n);
    return n;
}

}  // namespace

MapFeatures::MapFeatures(const PriorMap& map, const WireAidConfig& c)
    : planes(map.towers, c.plane_radius_m, c.plane_min_neighbours, c.plane_max_eigen_ratio) {
    for (const WireModel& w : map.wires) {
        if (w.coefficients.empty() || !(w.curve_b.x() > w.curve_a.x())) continue;
        wires.emplace_back(w);
    }
}

double PointVariance(const WireAidConfig& c, double range_m) {
    const double footprint = 0.5 * c.beam_divergence_mrad * 1e-3 * range_m;
    return c.range_noise_sigma_m * c.range_noise_sigma_m + footprint * footprint;
}

UpdateResult IteratedUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                            const std::vector<BodyPoint>& pts, const MapFeatures& map,
                            const UpdateConfig& config) {
    // Each point's predicted world covariance, for the gates (prior, as FAST-LIO2).
    Matrix6d P_pose;  // the (dp, dtheta) blocks of the 15 states
    P_pose << P_pred.block<3, 3>(eskf::kP, eskf::kP), P_pred.block<3, 3>(eskf::kP, eskf::kTheta),
        P_pred.block<3, 3>(eskf::kTheta, eskf::kP), P_pred.block<3, 3>(eskf::kTheta, eskf::kTheta);
    std::vector<Eigen::Matrix3d> S_points(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Matrix<double, 3, 6> J = PointPoseJacobian(x_pred.R, pts[i].p);
        S_points[i] = J * P_pose * J.transpose() + Eigen::Matrix3d::Identity() * pts[i].variance;
    }
    const Matrix15d P_inv = P_pred.ldlt().solve(Matrix15d::Identity());
    UpdateResult out;
    out.x = x_pred;
    out.P = P_pred;
    NominalState x = x_pred;
    for (int it = 0; it < config.max_iterations; ++it) {
        const Normal n = Assemble(x, pts, S_points, map, config.measurement);
        out.wire_points = n.wires;
        out.tower_points = n.towers;
        out.iterations = it + 1;
        if (n.wires + n.towers == 0) break;
        // Embed the pose columns (p at 0, theta at 6) into the 15 states.
        Eigen::Matrix<double, 15, 6> E = Eigen::Matrix<double, 15, 6>::Zero();
        E.block<3, 3>(eskf::kP, 0).setIdentity();
        E.block<3, 3>(eskf::kTheta, 3).setIdentity();
        const Matrix15d HtWH = E * n.A * E.transpose();
        const Vector15d HtWz = E * n.b;
        const Vector15d dx_j = x_pred.Minus(x);
        // FAST-LIO2 eq. (18) in information form: (P^-1 + H^T W H) dx = H^T W (H dx_j - z).
        const Matrix15d A = P_inv + HtWH;
        const Eigen::LDLT<Matrix15d> ldlt(A);
        const Vector15d dx = ldlt.solve(HtWH * dx_j - HtWz);
        const NominalState x_next = x_pred.Plus(dx);
        const Vector15d step = x.Minus(x_next);
        x = x_next;
        out.x = x;
        out.P = ldlt.solve(Matrix15d::Identity());
        out.information = n.A;
        if (step.segment<3>(eskf::kP).norm() < config.convergence_m &&
            step.segment<3>(eskf::kTheta).norm() < config.convergence_rad) {
            break;
        }
    }
    return out;
}

}  // namespace spanbench::localizer
