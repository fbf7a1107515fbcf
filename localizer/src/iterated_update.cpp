// The iterated error-state update of secant_plus.
#include "iterated_update.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tower_search.hpp"

namespace spanbench::localizer {
namespace {

using Matrix26d = Eigen::Matrix<double, 2, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix56d = Eigen::Matrix<double, 5, 6>;
using Matrix5d = Eigen::Matrix<double, 5, 5>;
using Vector5d = Eigen::Matrix<double, 5, 1>;

// One map-error group's blocks of the normal equations over its map columns: 0-2 the offset
// (a consider parameter, when its sigma > 0), 3-4 a wire's shape (estimated, when the map has
// shape states); [first, first + count) are in play. N^T W H, N^T W N, N^T W z, the prior.
struct GroupBlock {
    int id = 0, first = 0, count = 0;
    Matrix56d NH = Matrix56d::Zero();
    Matrix5d NN = Matrix5d::Zero();
    Vector5d Nr = Vector5d::Zero();
    Matrix5d prior = Matrix5d::Zero();
};

// Normal equations over the pose columns (dp, dtheta) and the groups' map columns.
struct Normal {
    Matrix6d A = Matrix6d::Zero();       // H^T W H
    Vector6d b = Vector6d::Zero();       // H^T W z
    Matrix6d A_scan = Matrix6d::Zero();  // the pose information with this scan's map errors
    std::vector<GroupBlock> groups;
    int wires = 0, towers = 0;
};

// Residuals that share one map error: r_i = H_i dx + N_i m + e_i, m ~ N(0, prior) the map
// columns of the feature (a wire's curve, a tower's cloud), e_i independent. The scan's pose
// information (degeneracy grading) follows from the Woodbury identity on D + N prior N^T, so
// the points of one feature cannot average its map error away.
class Group {
  public:
    Group(int id, double sigma_m, const Eigen::Matrix2d* shape_cov) {
        blk_.id = id;
        const bool offset = sigma_m > 0.0;
        blk_.first = offset ? 0 : 3;
        blk_.count = (offset ? 3 : 0) + (shape_cov ? 2 : 0);
        blk_.prior.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * sigma_m * sigma_m;
        if (shape_cov) blk_.prior.bottomRightCorner<2, 2>() = *shape_cov;
    }
    template <int R>  // R residual rows, fixed sizes (no allocation)
    void Add(const Eigen::Matrix<double, R, 6>& H, const Eigen::Matrix<double, R, 5>& N,
             const Eigen::Matrix<double, R, 1>& r, const Eigen::Matrix<double, R, R>& W) {
        const Eigen::Matrix<double, 6, R> HtW = H.transpose() * W;
        const Eigen::Matrix<double, 5, R> NtW = N.transpose() * W;
        HH_.noalias() += HtW * H;
        blk_.NH.noalias() += NtW * H;
        blk_.NN.noalias() += NtW * N;
        Hr_.noalias() += HtW * r;
        blk_.Nr.noalias() += NtW * r;
        ++count_;
    }
    void AddTo(Normal* n) const {
        if (count_ == 0) return;
        n->A += HH_;
        n->b += Hr_;
        if (blk_.count == 0) {  // exact
            n->A_scan += HH_;
            return;
        }
        const int f = blk_.first, k = blk_.count;
        const Eigen::MatrixXd NH = blk_.NH.middleRows(f, k);
        const Eigen::MatrixXd C = Eigen::MatrixXd(blk_.prior.block(f, f, k, k))
                                      .ldlt()
                                      .solve(Eigen::MatrixXd::Identity(k, k)) +
                                  blk_.NN.block(f, f, k, k);
        n->A_scan += HH_ - NH.transpose() * C.ldlt().solve(NH);
        n->groups.push_back(blk_);
    }

  private:
    GroupBlock blk_;
    Matrix6d HH_ = Matrix6d::Zero();
    Vector6d Hr_ = Vector6d::Zero();
    int count_ = 0;
};

// Huber weight on the whitened residual norm.
double Huber(double e, double k) { return e <= k ? 1.0 : k / e; }

// One robustly weighted residual with map Jacobian N = (dr/d(map offset) = -dr/dp, dr/d(shape)).
// W = noise^-1 by partial-pivoting LU, as Eigen inverts a dynamic-size matrix.
template <int R>
void AddResidual(Group* g, const Eigen::Matrix<double, R, 6>& H,
                 const Eigen::Matrix<double, R, 5>& N, const Eigen::Matrix<double, R, 1>& r,
                 const Eigen::Matrix<double, R, R>& noise, double huber_k) {
    const Eigen::Matrix<double, R, R> W =
        Eigen::PartialPivLU<Eigen::Matrix<double, R, R>>(noise).solve(
            Eigen::Matrix<double, R, R>::Identity());
    const double e = std::sqrt(std::max(0.0, r.dot(W * r)));
    g->Add<R>(H, N, r, Huber(e, huber_k) * W);
}

Normal Assemble(const NominalState& x, const std::vector<BodyPoint>& pts,
                const std::vector<Eigen::Matrix3d>& S_points, const std::vector<double>& radii,
                const MapFeatures& map, const ShapeStates& shapes, const WireAidConfig& c,
                bool towers, std::optional<WireMatches>& matched) {
    Normal n;
    if (!matched) matched = MatchWires(x, pts, S_points, radii, map, shapes, c);
    const auto [res, noises, wire_of, wire_hits] = std::move(*matched);
    matched.reset();
    // Point budget: evenly thinned; one map-error group per wire.
    std::vector<Group> groups;
    for (int g = 0; g < map.groups(); ++g) {
        const bool shaped = g < int(shapes.mean.size());
        const Eigen::Matrix2d cov = shaped ? shapes.Cov(std::size_t(g)) : Eigen::Matrix2d::Zero();
        groups.emplace_back(g, map.Sigma(g, c), shaped ? &cov : nullptr);
    }
    const std::size_t nw = std::min<std::size_t>(wire_hits.size(), c.max_wire_points);
    for (std::size_t k = 0; k < nw; ++k) {
        const int i = wire_hits[k * wire_hits.size() / std::max<std::size_t>(nw, 1)];
        const Matrix26d H = res[i].J * PointPoseJacobian(x.R, pts[i].p);
        Eigen::Matrix<double, 2, 5> N;
        N << -res[i].J, res[i].N;
        AddResidual<2>(&groups[wire_of[i]], H, N, res[i].r, noises[i], c.huber_k);
        ++n.wires;
    }
    const int budget = map.planes.empty() || !towers ? 0 : c.max_tower_points;
    // Level planes (ground, horizontal members) and the cloud outside the tower boxes constrain
    // the height only (level_plane_deg, cloud_height_only).
    const double level = c.level_plane_deg > 0.0 ? std::cos(c.level_plane_deg * M_PI / 180.0) : 2.0;
    const std::size_t stride = std::max<std::size_t>(1, pts.size() / std::max(budget, 1));
    for (std::size_t s = 0; s < stride && n.towers < budget; ++s) {
        for (std::size_t i = s; i < pts.size() && n.towers < budget; i += stride) {
            if (wire_of[i] >= 0) continue;
            const Eigen::Vector3d p_w = x.R * pts[i].p + x.p;
            LocalPlane pl;
            if (!map.planes.PlaneAt(p_w, &pl)) continue;
            const int group = map.CloudGroup(p_w);
            double r = pl.n.dot(p_w - pl.c);
            double noise = pts[i].variance + pl.variance;
            const bool cloud = c.cloud_height_only && group == map.groups() - 1;
            if (std::abs(pl.n.z()) >= level || cloud) {
                // The point's height above the plane where it stands (zero at the truth, unlike
                // the distance along a vertical normal through the plane's centroid, off by the
                // slope times the offset from it). The horizontal derivative is left out, so the
                // point's horizontal uncertainty, through the plane's slope, becomes noise. Of
                // the cloud only level planes give it (45 deg without the level rule): a steeper
                // one (a crown, rough or steep ground, a wall) answers a horizontal error in
                // height, and measured on a steep forested world its heights cost 0.37 -> 0.53 m.
                const double nz = pl.n.z();
                if (std::abs(nz) < (c.level_plane_deg > 0.0 ? level : M_SQRT1_2)) continue;
                const Eigen::Vector2d slope = pl.n.head<2>() / nz;
                r /= nz;
                noise = noise / (nz * nz) + slope.dot(S_points[i].topLeftCorner<2, 2>() * slope);
                pl.n = Eigen::Vector3d::UnitZ();
            }
            const double S = pl.n.dot(S_points[i] * pl.n) + noise;
            if (r * r > c.plane_gate_chi2 * S) continue;
            const Eigen::Matrix<double, 1, 6> H =
                pl.n.transpose() * PointPoseJacobian(x.R, pts[i].p);
            Eigen::Matrix<double, 1, 5> N = Eigen::Matrix<double, 1, 5>::Zero();
            N.leftCols<3>() = -pl.n.transpose();
            AddResidual<1>(&groups[group], H, N, Eigen::Matrix<double, 1, 1>(r),
                           Eigen::Matrix<double, 1, 1>(noise), c.huber_k);
            ++n.towers;
        }
    }
    for (const Group& g : groups) g.AddTo(&n);
    return n;
}

// z = (15 error states, the map columns of the groups seen); each map column's place among
// the filter's map columns (C's column), or -1 for a fresh offset (uncorrelated with all).
struct Layout {
    std::vector<int> ids;
    std::vector<int> col;       // per map column of z
    std::vector<double> fresh;  // per map column: a fresh offset's prior variance
    int dim = 15;
};

Layout LayoutOf(const Normal& n, int consider_cols) {
    Layout l;
    for (const GroupBlock& gb : n.groups) {
        l.ids.push_back(gb.id);
        for (int j = gb.first; j < gb.first + gb.count; ++j) {
            const bool fresh = j < 3 && consider_cols == 0;
            l.col.push_back(fresh ? -1 : j < 3 ? 3 * gb.id + j : consider_cols + 2 * gb.id + j - 3);
            l.fresh.push_back(fresh ? gb.prior(j, j) : 0.0);
            ++l.dim;
        }
    }
    return l;
}

// One iteration's linear system: its layout, the joint prior of everything the filter carries
// (all = 15 states, its map columns) against z, Q = P_all[:, z], and P_zz^-1, M = H^T W H,
// the factorised P_zz^-1 + M and the step dz.
struct Linearisation {
    Layout layout;
    Eigen::MatrixXd Q, P_inv, M;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::VectorXd dz;
};

// Q = P_all[:, z] and P_zz.
void PriorOf(const Layout& l, const Matrix15d& P, const Matrix15Xd& C, const ShapeStates& s,
             Eigen::MatrixXd* Q, Eigen::MatrixXd* P_zz) {
    const Eigen::Index cols = C.cols(), n = 15 + cols;
    *Q = Eigen::MatrixXd::Zero(n, l.dim);
    Q->topLeftCorner(15, 15) = P;
    Q->bottomLeftCorner(cols, 15) = C.transpose();
    for (int i = 15; i < l.dim; ++i) {
        const int c = l.col[std::size_t(i - 15)];
        if (c < 0) continue;
        Q->col(i).head<15>() = C.col(c);
        Q->col(i).tail(cols) = s.P.col(c);
    }
    *P_zz = Eigen::MatrixXd::Zero(l.dim, l.dim);
    for (int i = 0; i < l.dim; ++i) {
        const int c = i < 15 ? i : l.col[std::size_t(i - 15)];
        if (c < 0) {
            (*P_zz)(i, i) = l.fresh[std::size_t(i - 15)];
        } else {
            P_zz->row(i) = Q->row(i < 15 ? i : 15 + c);
        }
    }
}

// The posterior of the last iteration. Every estimated column (the 15 states, the shapes unless
// they are considered) takes the optimal gain; the consider offsets (and considered shapes) take
// none (Schmidt), so their block stays their prior,
// and for the rest P_all+ = P_all - Q G Q^T with G = M - M P_opt M (Woodbury: H^T S^-1 H),
// the means move by Q P_zz^-1 dz (Gaussian conditioning on z). Only the estimated rows are
// formed (with the shapes off, the 15 states' alone).
void Posterior(const Linearisation& l, const Matrix15d& P, const Matrix15Xd& C,
               const ShapeStates& s, UpdateResult* out) {
    const Eigen::Index dim = l.M.rows(), cols = C.cols(), cc = s.consider_cols;
    const Eigen::MatrixXd P_opt = l.ldlt.solve(Eigen::MatrixXd::Identity(dim, dim));
    const Eigen::MatrixXd G = l.M - l.M * P_opt * l.M;
    const Eigen::MatrixXd QG_x = l.Q.topRows<15>() * G;
    out->P = P - QG_x * l.Q.topRows<15>().transpose();
    out->P = 0.5 * (out->P + out->P.transpose());
    out->shapes = s;
    if (cols == 0) return;
    out->C = C - QG_x * l.Q.bottomRows(cols).transpose();
    const Eigen::Index ns = cols - cc;  // the shapes' rows; the consider block is never updated
    if (ns == 0 || !s.estimated) return;
    Eigen::MatrixXd& Pm = out->shapes.P;
    Pm.bottomRows(ns) -= l.Q.bottomRows(ns) * G * l.Q.bottomRows(cols).transpose();
    Pm.topRightCorner(cc, ns) = Pm.bottomLeftCorner(ns, cc).transpose();
    Pm.bottomRightCorner(ns, ns) =
        0.5 * (Pm.bottomRightCorner(ns, ns) + Pm.bottomRightCorner(ns, ns).transpose()).eval();
    const Eigen::VectorXd d = l.Q.bottomRows(ns) * (l.P_inv * l.dz);
    for (std::size_t k = 0; k < s.mean.size(); ++k) {
        out->shapes.mean[k] += d.segment<2>(2 * Eigen::Index(k));
    }
}

}  // namespace

UpdateResult IteratedUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                            const Matrix15Xd& C_pred, const ShapeStates& shapes,
                            const std::vector<BodyPoint>& pts, const MapFeatures& map,
                            const UpdateConfig& config) {
    // Each point's predicted world covariance, for the gates (prior, as FAST-LIO2). A shape
    // moves its wire sideways by up to |mean| + 3 sigma: the index radius grows by that.
    double shape_reach = 0.0;
    for (std::size_t k = 0; k < shapes.mean.size(); ++k) {
        shape_reach = std::max(shape_reach,
                               std::abs(shapes.mean[k].x()) + 3.0 * std::sqrt(shapes.Cov(k)(0, 0)));
    }
    const Matrix6d P_pose = PoseBlock(P_pred);
    std::vector<Eigen::Matrix3d> S_points(pts.size());
    std::vector<double> radii(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Matrix<double, 3, 6> J = PointPoseJacobian(x_pred.R, pts[i].p);
        S_points[i] = J * P_pose * J.transpose() + Eigen::Matrix3d::Identity() * pts[i].variance;
        radii[i] = WireIndex::GateRadius(config.measurement.wire_gate_chi2, S_points[i].trace(),
                                         pts[i].variance, map.index.max_fit_error_m()) +
                   shape_reach;
    }
    UpdateResult out;
    out.x = x_pred;
    out.P = P_pred;
    out.C = C_pred;
    out.shapes = shapes;
    NominalState x = x_pred;  // the linearisation point; the prior stays x_pred
    // The search leaves out the points a wire explains: an along shift keeps them on it.
    const Eigen::Matrix3d P_pos = P_pred.block<3, 3>(eskf::kP, eskf::kP);
    std::optional<WireMatches> matched;  // at the prediction: the first iteration's, unshifted
    if (TowerSearchWanted(P_pos, config.measurement)) {
        matched = MatchWires(x_pred, pts, S_points, radii, map, shapes, config.measurement);
    }
    const TowerSearch search =
        SearchTowerShift(x_pred, P_pos, pts, matched ? matched->wire_of : std::vector<int>{}, map,
                         config.measurement);
    if (search.shift) {
        x.p += *search.shift;
        matched.reset();
    }
    const bool towers = !search.ambiguous;
    std::optional<Linearisation> last;  // the last iteration that updated
    for (int it = 0; it < config.max_iterations; ++it) {
        const Normal n =
            Assemble(x, pts, S_points, radii, map, shapes, config.measurement, towers, matched);
        out.wire_points = n.wires;
        out.tower_points = n.towers;
        out.iterations = it + 1;
        if (n.wires + n.towers == 0) break;
        Layout layout = LayoutOf(n, shapes.consider_cols);
        const int dim = layout.dim;
        Eigen::MatrixXd M = Eigen::MatrixXd::Zero(dim, dim);  // H^T W H
        Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);       // H^T W z
        const int pose_at[2] = {eskf::kP, eskf::kTheta};      // the 6 pose columns in 15
        for (int u = 0; u < 2; ++u) {
            b.segment<3>(pose_at[u]) = n.b.segment<3>(3 * u);
            for (int v = 0; v < 2; ++v) {
                M.block<3, 3>(pose_at[u], pose_at[v]) = n.A.block<3, 3>(3 * u, 3 * v);
            }
        }
        int at = 15;
        for (const GroupBlock& gb : n.groups) {
            const int f = gb.first, k = gb.count;
            M.block(at, at, k, k) = gb.NN.block(f, f, k, k);
            b.segment(at, k) = gb.Nr.segment(f, k);
            for (int u = 0; u < 2; ++u) {
                M.block(at, pose_at[u], k, 3) = gb.NH.block(f, 3 * u, k, 3);
                M.block(pose_at[u], at, 3, k) = gb.NH.block(f, 3 * u, k, 3).transpose();
            }
            at += k;
        }
        // FAST-LIO2 eq. (18) in information form on z, the map columns linearised at their
        // means (the residuals are linear in them): (P_zz^-1 + M) dz = M dz_j - b. The prior
        // depends only on the groups seen: kept while they stay the same.
        Eigen::VectorXd dz_j = Eigen::VectorXd::Zero(dim);
        dz_j.head<15>() = x_pred.Minus(x);
        Eigen::MatrixXd Q, P_inv;
        if (last && layout.ids == last->layout.ids) {
            Q = std::move(last->Q);
            P_inv = std::move(last->P_inv);
        } else {
            Eigen::MatrixXd P_zz;
            PriorOf(layout, P_pred, C_pred, shapes, &Q, &P_zz);
            P_inv = P_zz.ldlt().solve(Eigen::MatrixXd::Identity(dim, dim));
        }
        Eigen::LDLT<Eigen::MatrixXd> ldlt(P_inv + M);
        Eigen::VectorXd dz = ldlt.solve(M * dz_j - b);
        last = Linearisation{std::move(layout), std::move(Q), std::move(P_inv), M,
                             std::move(ldlt),   std::move(dz)};
        const NominalState x_next = x_pred.Plus(last->dz.head<15>());
        const Vector15d step = x.Minus(x_next);
        x = x_next;
        out.x = x;
        out.information = n.A_scan;
        if (step.segment<3>(eskf::kP).norm() < config.convergence_m &&
            step.segment<3>(eskf::kTheta).norm() < config.convergence_rad) {
            break;
        }
    }
    if (last) Posterior(*last, P_pred, C_pred, shapes, &out);
    return out;
}

}  // namespace spanbench::localizer
