// What secant_plus's update matches against: wire curves with their shape priors, tower
// planes and boxes (the map-error groups), the wire index.
#include <algorithm>
#include <cmath>

#include "iterated_update.hpp"

namespace spanbench::localizer {
namespace {

bool HasShapes(const WireAidConfig& c) {
    return c.sag_temperature_sigma_k > 0.0 || c.swing_sigma_deg > 0.0;
}

// The index is complete for gate radii up to this (the gate radius is ~0.5-1 m while the
// filter tracks; beyond it a point is tried against every wire), plus 3 sigma of the widest
// swing prior (a shape widens the radius by its reach) ...
constexpr double kIndexReachM = 2.0;
// ... up to this much for the swing (a 15 m sag at 5 deg; the index's cells grow with its
// reach, and beyond it every wire is tried, which is exact).
constexpr double kMaxShapeReachM = 4.0;

// Where the wire hangs: the tower box its plane passes through within 60 m beyond each curve
// end (its centre's abscissa: a suspension string hangs at the tower's axis, a tension string
// within a few metres of it); the curve's end when there is none. The sag and swing change
// vanish there, not at the curve's ends: between the two lies a tilt of the change.
void Attach(const std::vector<TowerBox>& boxes, WireCurve* w) {
    double ya = w->y_begin(), yb = w->y_end();
    for (const TowerBox& b : boxes) {
        const Eigen::Vector3d centre = 0.5 * (b.min + b.max).cast<double>();
        const double y = w->ToPlane(centre).y();
        const Eigen::Vector2d xy = RotateFromWirePlane(w->yaw(), {w->lateral(), y});
        const Eigen::Vector2f q = xy.cast<float>(), grow = Eigen::Vector2f::Constant(2.0f);
        if (!((q.array() >= (b.min.head<2>() - grow).array()).all() &&
              (q.array() <= (b.max.head<2>() + grow).array()).all())) {
            continue;  // the wire's plane misses this tower
        }
        if (y < w->y_begin() && w->y_begin() - y < 60.0 && (ya == w->y_begin() || y > ya)) ya = y;
        if (y > w->y_end() && y - w->y_end() < 60.0 && (yb == w->y_end() || y < yb)) yb = y;
    }
    w->SetAttachments(ya, yb);
}

// A wire's shape prior, diag(lateral^2, vertical^2): a = 1 / f''(mid) clamped to
// [200, 5000] m (fragments, taut pieces), the sag change dS = 1.5 a alpha sigma_T, the swing
// S sin(phi) with S = L^2 / (8 a) over the span L between its attachments. Floor 1 mm: a
// prior with a zero sigma is an exact state, not a shape state.
Eigen::Matrix2d ShapePrior(const WireCurve& w, const WireAidConfig& c) {
    const double a = std::clamp(1.0 / std::max(w.MidCurvature(), 1e-6), 200.0, 5000.0);
    const double length = w.attachment_b() - w.attachment_a();
    const double sag = length * length / (8.0 * a);
    const double vertical = 1.5 * a * c.expansion_per_k * c.sag_temperature_sigma_k;
    const double lateral = sag * std::sin(c.swing_sigma_deg * M_PI / 180.0);
    const Eigen::Vector2d sigma = Eigen::Vector2d(lateral, vertical).cwiseMax(1e-3);
    return sigma.cwiseAbs2().asDiagonal();
}

// The map's usable wires, hung at their towers when they carry shapes.
std::vector<WireCurve> CurvesOf(const PriorMap& map, const WireAidConfig& c) {
    std::vector<WireCurve> wires;
    for (const WireModel& w : map.wires) {
        if (w.coefficients.empty() || !(w.curve_b.x() > w.curve_a.x())) continue;
        wires.emplace_back(w);
        if (HasShapes(c)) Attach(map.tower_boxes, &wires.back());
    }
    return wires;
}

double IndexReach(const std::vector<WireCurve>& wires, const WireAidConfig& c) {
    double swing = 0.0;
    if (HasShapes(c)) {
        for (const WireCurve& w : wires) swing = std::max(swing, std::sqrt(ShapePrior(w, c)(0, 0)));
    }
    return kIndexReachM + std::min(3.0 * swing, kMaxShapeReachM);
}

// The best gated wire for one point among its candidates (ascending, as the full loop): its
// residual with Jacobians and noise. The gate adds the shape's covariance.
bool MatchWire(const MapFeatures& map, const ShapeStates& shapes,
               const std::vector<int>& candidates, const WireAidConfig& c,
               const Eigen::Vector3d& p_w, const Eigen::Matrix3d& S_point, double point_var,
               CurveResidual* best_res, Eigen::Matrix2d* noise, int* wire) {
    double best = c.wire_gate_chi2;
    bool found = false;
    for (const int k : candidates) {
        const WireCurve& w = map.wires[std::size_t(k)];
        const bool shaped = !shapes.mean.empty();
        CurveResidual res;
        if (!PointToCurve(w, p_w, c.wire_end_margin_m,
                          shaped ? shapes.mean[std::size_t(k)] : WireShape::Zero(), &res)) {
            continue;
        }
        if (res.r.cwiseAbs().maxCoeff() > 30.0) continue;  // far: skip the 2x2 solve
        const Eigen::Matrix2d Rn = res.J * res.J.transpose() * point_var +
                                   Eigen::Matrix2d::Identity() * w.fit_error_m() * w.fit_error_m();
        Eigen::Matrix2d S = res.J * S_point * res.J.transpose() + Rn;
        if (shaped) S += res.N * shapes.Cov(std::size_t(k)) * res.N.transpose();
        const double m = res.r.dot(S.ldlt().solve(res.r));  // Mahalanobis on the prediction
        if (m < best) {
            best = m;
            found = true;
            *best_res = res;
            *noise = Rn;
            *wire = k;
        }
    }
    return found;
}

}  // namespace

MapFeatures::MapFeatures(const PriorMap& map, const WireAidConfig& c)
    : wires(CurvesOf(map, c)),
      planes(map.towers, c.plane_radius_m, c.plane_min_neighbours, c.plane_max_eigen_ratio),
      boxes(map.tower_boxes),
      index(wires, c.wire_end_margin_m, IndexReach(wires, c)),
      cloud_voxel_m(map.voxel_m) {
    if (HasShapes(c)) {
        for (const WireCurve& w : wires) shape_prior.push_back(ShapePrior(w, c));
    }
}

double MapFeatures::Sigma(int group, const WireAidConfig& c) const {
    return group < int(wires.size()) ? c.map_sigma_m : c.cloud_sigma_m;
}

int MapFeatures::BoxNear(const Eigen::Vector3d& p, double grow_m) const {
    const Eigen::Vector3f q = p.cast<float>(), grow = Eigen::Vector3f::Constant(float(grow_m));
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        if ((q.array() >= (boxes[b].min - grow).array()).all() &&
            (q.array() <= (boxes[b].max + grow).array()).all()) {
            return int(b);
        }
    }
    return -1;
}

int MapFeatures::CloudGroup(const Eigen::Vector3d& p) const {
    const int b = BoxNear(p, 2.0);
    return b < 0 ? groups() - 1 : int(wires.size()) + b;
}

ShapeStates ShapeStates::Prior(const MapFeatures& map, const WireAidConfig& c, int consider_cols) {
    ShapeStates s;
    s.consider_cols = consider_cols;
    s.estimated = !c.consider_shapes;
    s.mean.assign(map.shape_prior.size(), WireShape::Zero());
    const Eigen::Index dim = consider_cols + 2 * Eigen::Index(s.mean.size());
    s.P = Eigen::MatrixXd::Zero(dim, dim);
    for (int g = 0; g < consider_cols / 3; ++g) {
        const double sigma = map.Sigma(g, c);
        s.P.block<3, 3>(3 * g, 3 * g) = Eigen::Matrix3d::Identity() * sigma * sigma;
    }
    // Correlated across wires (WireAidConfig::shape_correlation): vertical rho s_k s_j, lateral
    // rho cos(yaw_k - yaw_j) s_k s_j (one wind across planes of different headings).
    const double rho = c.shape_correlation;
    for (std::size_t k = 0; k < s.mean.size(); ++k) {
        const Eigen::Index at = consider_cols + 2 * Eigen::Index(k);
        s.P.block<2, 2>(at, at) = map.shape_prior[k];
        for (std::size_t j = 0; j < k; ++j) {
            const Eigen::Index bt = consider_cols + 2 * Eigen::Index(j);
            const Eigen::Vector2d sk = map.shape_prior[k].diagonal().cwiseSqrt();
            const Eigen::Vector2d sj = map.shape_prior[j].diagonal().cwiseSqrt();
            const double cos_yaw = std::cos(map.wires[k].yaw() - map.wires[j].yaw());
            const Eigen::Matrix2d cross =
                rho * Eigen::Vector2d(cos_yaw * sk.x() * sj.x(), sk.y() * sj.y()).asDiagonal();
            s.P.block<2, 2>(at, bt) = cross;
            s.P.block<2, 2>(bt, at) = cross;
        }
    }
    return s;
}

double PointVariance(const WireAidConfig& c, double range_m) {
    const double footprint = 0.5 * c.beam_divergence_mrad * 1e-3 * range_m;
    return c.range_noise_sigma_m * c.range_noise_sigma_m + footprint * footprint;
}

WireMatches MatchWires(const NominalState& x, const std::vector<BodyPoint>& pts,
                       const std::vector<Eigen::Matrix3d>& S_points,
                       const std::vector<double>& radii, const MapFeatures& map,
                       const ShapeStates& shapes, const WireAidConfig& c) {
    WireMatches m{std::vector<CurveResidual>(pts.size()),
                  std::vector<Eigen::Matrix2d>(pts.size()),
                  std::vector<int>(pts.size(), -1),
                  {}};
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Eigen::Vector3d p_w = x.R * pts[i].p + x.p;
        const std::vector<int>& near = map.index.Near(p_w, radii[i]);
        if (near.empty()) continue;
        if (MatchWire(map, shapes, near, c, p_w, S_points[i], pts[i].variance, &m.res[i],
                      &m.noises[i], &m.wire_of[i])) {
            m.hits.push_back(int(i));
        }
    }
    return m;
}

}  // namespace spanbench::localizer
