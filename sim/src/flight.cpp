// Flight path from the world's towers and catenaries, speed profile and the ground-truth state.
#include "spanbench/sim/flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "spanbench/sim/flight_policy.hpp"

namespace spanbench::sim {

namespace {
constexpr double kPeak = 1.875;  // peak of d/du (10u³ − 15u⁴ + 6u⁵)
constexpr double kGravity = 9.80665;
constexpr double kTiltHalfWindow = 0.25;  // [s] attitude follows the 0.5 s mean acceleration
}  // namespace

SpeedProfile::SpeedProfile(double length_m, double cruise_mps, double max_accel_mps2,
                           const std::vector<double>& stops_m, double hover_s,
                           double start_hold_s) {
    std::vector<double> stops = {0.0};
    for (double s : stops_m) {
        if (s > 1.0 && s < length_m - 1.0) stops.push_back(s);
    }
    std::sort(stops.begin(), stops.end());
    stops.push_back(length_m);
    double t = 0.0;
    if (start_hold_s > 0.0) {
        pieces_.push_back({0.0, start_hold_s, 0.0, 0.0, 0.0});
        t = start_hold_s;
    }
    for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
        const double a = stops[i], d = stops[i + 1] - stops[i];
        if (d <= 0.0) continue;
        // A quintic ramp 0 → v peaks at 1.875·v/T, takes T = 1.875·v/a_max and covers v·T/2;
        // shorten v when the segment is too short for two ramps.
        const double v = std::min(cruise_mps, std::sqrt(max_accel_mps2 * d / kPeak));
        const double T_ramp = kPeak * v / max_accel_mps2;
        const double d_ramp = 0.5 * v * T_ramp;
        const double T_cruise = std::max(0.0, (d - 2.0 * d_ramp) / v);
        pieces_.push_back({t, T_ramp, a, 0.0, v});
        t += T_ramp;
        if (T_cruise > 0.0) pieces_.push_back({t, T_cruise, a + d_ramp, v, v});
        t += T_cruise;
        pieces_.push_back({t, T_ramp, a + d - d_ramp, v, 0.0});
        t += T_ramp;
        if (hover_s > 0.0 && i + 2 < stops.size()) {
            pieces_.push_back({t, hover_s, a + d, 0.0, 0.0});
            t += hover_s;
        }
    }
    if (pieces_.empty()) pieces_.push_back({0.0, 0.0, 0.0, 0.0, 0.0});
}

double SpeedProfile::duration_s() const { return pieces_.back().t0 + pieces_.back().T; }

void SpeedProfile::At(double t, double* s, double* v, double* a, double* j) const {
    t = std::clamp(t, 0.0, duration_s());
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                               [](double x, const Piece& p) { return x < p.t0; });
    const Piece& p = *(it == pieces_.begin() ? it : it - 1);
    const double tau = std::clamp(t - p.t0, 0.0, p.T);
    const double dv = p.v1 - p.v0;
    double jerk = 0.0;
    if (p.T <= 0.0 || dv == 0.0) {
        *s = p.s0 + p.v0 * tau;
        *v = p.v0;
        *a = 0.0;
    } else {
        // Minimum-jerk blend 10u³ − 15u⁴ + 6u⁵: acceleration and jerk vanish at both ends.
        const double u = tau / p.T, u2 = u * u, u3 = u2 * u;
        *s = p.s0 + p.v0 * tau + dv * p.T * (2.5 * u2 * u2 - 3.0 * u2 * u3 + u3 * u3);
        *v = p.v0 + dv * (10.0 * u3 - 15.0 * u2 * u2 + 6.0 * u2 * u3);
        *a = dv / p.T * (30.0 * u2 - 60.0 * u3 + 30.0 * u2 * u2);
        jerk = dv / (p.T * p.T) * (60.0 * u - 180.0 * u2 + 120.0 * u3);
    }
    if (j) *j = jerk;
}

namespace {

// Lateral offset (positive = left of dir) of a point from the axis through `base` along `dir`.
double Lateral(const Eigen::Vector2d& base, const Eigen::Vector2d& dir, const Eigen::Vector3d& p) {
    const Eigen::Vector2d d = p.head<2>() - base;
    return dir.x() * d.y() - dir.y() * d.x();
}

// Box filter of half-width `half` samples, applied twice (triangular kernel); clamped at ends.
void Smooth(std::vector<Eigen::Vector3d>& pts, int half) {
    if (half <= 0 || pts.size() < 3) return;
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<Eigen::Vector3d> prefix(pts.size() + 1, Eigen::Vector3d::Zero());
        for (std::size_t i = 0; i < pts.size(); ++i) prefix[i + 1] = prefix[i] + pts[i];
        const int n = static_cast<int>(pts.size());
        for (int i = 0; i < n; ++i) {
            const int lo = std::max(0, i - half), hi = std::min(n - 1, i + half);
            pts[i] = (prefix[hi + 1] - prefix[lo]) / (hi - lo + 1);
        }
    }
}

}  // namespace

namespace {
// Height of the reference wire(s) of span i at fraction f (the catenary; the highest wire over
// the axis).
double WireZ(const worlds::World& world, const FlightConfig& c, const worlds::Wire* ref, int i,
             double f) {
    if (c.pattern == FlightPattern::kInspection) return ref->curve.Z(f * ref->curve.length());
    double zc = -std::numeric_limits<double>::infinity();
    for (const worlds::Wire& w : world.wires) {
        if (w.span == i) zc = std::max(zc, w.curve.Z(f * w.curve.length()));
    }
    return zc;
}

SpeedProfile BuildPath(const worlds::World& world, const FlightConfig& c, HeightPolicy policy,
                       CubicSpline* x, CubicSpline* y, CubicSpline* z) {
    const int last = c.last_tower < 0 ? static_cast<int>(world.towers.size()) - 1 : c.last_tower;
    if (last >= static_cast<int>(world.towers.size()) || last <= c.first_tower) {
        throw std::invalid_argument("flight: towers " + std::to_string(c.first_tower) + ".." +
                                    std::to_string(last) + " not in a world of " +
                                    std::to_string(world.towers.size()) + " towers");
    }
    const double sign = c.left_side ? 1.0 : -1.0;
    std::vector<Eigen::Vector3d> pts;
    double mean_z = 0.0;  // of the span ends (the tower offsets), for the constant policy
    for (int pass = 0; pass < 2; ++pass) {
        for (int i = c.first_tower; i < last; ++i) {
            const Eigen::Vector2d b0 = world.towers[i].base.head<2>();
            const Eigen::Vector2d b1 = world.towers[i + 1].base.head<2>();
            const double L = (b1 - b0).norm();
            const Eigen::Vector2d dir = (b1 - b0) / L, normal(-dir.y(), dir.x());
            const worlds::Wire* ref = nullptr;  // outermost conductor on the flight side
            double ref_lat = -std::numeric_limits<double>::infinity();
            for (const worlds::Wire& w : world.wires) {
                if (w.span != i || (c.pattern == FlightPattern::kInspection && w.phase < 0))
                    continue;
                const double lat = sign * Lateral(b0, dir, w.curve.p0());
                if (lat > ref_lat) ref_lat = lat, ref = &w;
            }
            if (!ref)
                throw std::invalid_argument("flight: span " + std::to_string(i) + " has no wires");
            const double z_start = WireZ(world, c, ref, i, 0.0) + c.height_offset_m;
            const double z_end = WireZ(world, c, ref, i, 1.0) + c.height_offset_m;
            if (pass == 0) {
                mean_z += 0.5 * (z_start + z_end) / (last - c.first_tower);
                continue;
            }
            const int n = std::max(2, static_cast<int>(std::ceil(L)));
            for (int k = 0; k < n + (i + 1 == last ? 1 : 0); ++k) {
                const double f = static_cast<double>(k) / n;
                double lat = 0.0, zc = -std::numeric_limits<double>::infinity();
                if (c.pattern == FlightPattern::kInspection) {
                    lat = (1 - f) * Lateral(b0, dir, ref->curve.p0()) +
                          f * Lateral(b0, dir, ref->curve.p1()) + sign * c.lateral_offset_m;
                    zc = ref->curve.Z(f * ref->curve.length());
                } else {
                    lat = sign * c.lateral_offset_m;
                    for (const worlds::Wire& w : world.wires) {
                        if (w.span == i) zc = std::max(zc, w.curve.Z(f * w.curve.length()));
                    }
                }
                const Eigen::Vector2d xy = b0 + dir * (f * L) + normal * lat;
                pts.emplace_back(
                    xy.x(), xy.y(),
                    PolicyHeight(policy, zc + c.height_offset_m, z_start, z_end, f, mean_z));
            }
        }
    }
    // Straight lead-in / lead-out along the first / last span, level.
    const Eigen::Vector3d d0 = (pts[1] - pts[0]).normalized(),
                          d1 = (pts.back() - pts[pts.size() - 2]).normalized();
    const int lead = static_cast<int>(std::ceil(c.lead_m));
    std::vector<Eigen::Vector3d> all;
    for (int k = lead; k >= 1; --k) {
        Eigen::Vector3d p = pts.front() - Eigen::Vector3d(d0.x(), d0.y(), 0.0).normalized() * k;
        p.z() = pts.front().z();
        all.push_back(p);
    }
    all.insert(all.end(), pts.begin(), pts.end());
    for (int k = 1; k <= lead; ++k) {
        Eigen::Vector3d p = pts.back() + Eigen::Vector3d(d1.x(), d1.y(), 0.0).normalized() * k;
        p.z() = pts.back().z();
        all.push_back(p);
    }
    Smooth(all, static_cast<int>(std::lround(0.5 * c.smoothing_m)));
    // Knots every ~2 m at the cumulative chord length (≈ arc length) of the smoothed samples.
    std::vector<double> s = {0.0}, xs = {all[0].x()}, ys = {all[0].y()}, zs = {all[0].z()};
    double acc = 0.0;
    for (std::size_t i = 1; i < all.size(); ++i) {
        acc += (all[i] - all[i - 1]).norm();
        if (acc - s.back() < 2.0 && i + 1 < all.size()) continue;
        s.push_back(acc), xs.push_back(all[i].x()), ys.push_back(all[i].y()),
            zs.push_back(all[i].z());
    }
    *x = CubicSpline(s, xs), *y = CubicSpline(s, ys), *z = CubicSpline(s, zs);
    std::vector<double> stops;
    if (c.hover_at_towers_s > 0.0) {
        for (int i = c.first_tower + 1; i < last; ++i) {
            double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
            for (std::size_t k = 0; k < s.size(); ++k) {
                const double d =
                    (Eigen::Vector2d(xs[k], ys[k]) - world.towers[i].base.head<2>()).norm();
                if (d < best) best = d, best_s = s[k];
            }
            stops.push_back(best_s);
        }
    }
    return SpeedProfile(s.back(), c.speed_kmh / 3.6, c.max_accel_mps2, stops, c.hover_at_towers_s,
                        c.start_hold_s);
}
}  // namespace

FlightTrajectory::FlightTrajectory(const worlds::World& world, const FlightConfig& config,
                                   HeightPolicy height_policy)
    : speed_(BuildPath(world, config, height_policy, &x_, &y_, &z_)),
      tilt_(config.tilt_with_acceleration) {
    duration_ = config.duration_s > 0.0 ? std::min(config.duration_s, speed_.duration_s())
                                        : speed_.duration_s();
}

double FlightTrajectory::duration_s() const { return duration_; }

ReferenceState FlightTrajectory::Reference(double t) const {
    const Kinematics k = Evaluate(t);
    return {k.p, k.v, k.a, k.yaw, k.yaw_rate};
}

FlightTrajectory::Kinematics FlightTrajectory::Evaluate(double t) const {
    double s = 0, v = 0, a = 0, j = 0;
    speed_.At(t, &s, &v, &a, &j);
    double p[3], d1[3], d2[3], d3[3];
    x_.Evaluate(s, &p[0], &d1[0], &d2[0], &d3[0]);
    y_.Evaluate(s, &p[1], &d1[1], &d2[1], &d3[1]);
    z_.Evaluate(s, &p[2], &d1[2], &d2[2], &d3[2]);
    const Eigen::Vector3d P1(d1[0], d1[1], d1[2]), P2(d2[0], d2[1], d2[2]), P3(d3[0], d3[1], d3[2]);
    Kinematics k;
    k.p = Eigen::Vector3d(p[0], p[1], p[2]);
    k.v = P1 * v;
    k.a = P2 * (v * v) + P1 * a;
    k.j = P3 * (v * v * v) + 3.0 * P2 * (v * a) + P1 * j;
    // Yaw follows the horizontal tangent: ψ = atan2(y', x'), dψ/ds = (x'y'' − y'x'')/(x'² + y'²).
    const double N = d1[0] * d2[1] - d1[1] * d2[0], D = d1[0] * d1[0] + d1[1] * d1[1];
    const double dN = d1[0] * d3[1] - d1[1] * d3[0], dD = 2.0 * (d1[0] * d2[0] + d1[1] * d2[1]);
    const double psi_s = N / D, psi_ss = (dN * D - N * dD) / (D * D);
    k.yaw = std::atan2(d1[1], d1[0]);
    k.yaw_rate = psi_s * v;
    k.yaw_accel = psi_ss * v * v + psi_s * a;
    return k;
}

void FlightTrajectory::Attitude(double t, const Kinematics& k, Eigen::Matrix3d* R,
                                Eigen::Vector3d* w) const {
    const Eigen::Vector3d xc(std::cos(k.yaw), std::sin(k.yaw), 0.0);
    const Eigen::Vector3d dxc =
        k.yaw_rate * Eigen::Vector3d(-std::sin(k.yaw), std::cos(k.yaw), 0.0);
    // Thrust axis z_b ∥ ā − g, with ā the acceleration averaged over ±kTiltHalfWindow:
    // ā = (v(t+Δ) − v(t−Δ))/2Δ and dā/dt = (a(t+Δ) − a(t−Δ))/2Δ are continuous, so ω is too.
    const Kinematics kp = Evaluate(t + kTiltHalfWindow), km = Evaluate(t - kTiltHalfWindow);
    const Eigen::Vector3d f =
        (kp.v - km.v) / (2.0 * kTiltHalfWindow) + Eigen::Vector3d(0.0, 0.0, kGravity);
    const Eigen::Vector3d df = (kp.a - km.a) / (2.0 * kTiltHalfWindow);
    const double nf = f.norm();
    const Eigen::Vector3d z = f / nf, dz = (df - z * z.dot(df)) / nf;
    // x_b keeps the yaw heading: y_b ⟂ (z_b, heading), x_b = y_b × z_b.
    const Eigen::Vector3d u = z.cross(xc), du = dz.cross(xc) + z.cross(dxc);
    const double nu = u.norm();
    const Eigen::Vector3d y = u / nu, dy = (du - y * y.dot(du)) / nu;
    const Eigen::Vector3d x = y.cross(z), dx = dy.cross(z) + y.cross(dz);
    R->col(0) = x, R->col(1) = y, R->col(2) = z;
    Eigen::Matrix3d dR;
    dR.col(0) = dx, dR.col(1) = dy, dR.col(2) = dz;
    const Eigen::Matrix3d W = R->transpose() * dR;  // [ω]× in the body frame
    *w = 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

BodyState FlightTrajectory::Motion(double t) const {
    const Kinematics k = Evaluate(t);
    BodyState st;
    st.T_world_body.translation() = k.p;
    st.velocity_world = k.v;
    st.acceleration_world = k.a;
    if (tilt_) {
        Eigen::Matrix3d R;
        Attitude(t, k, &R, &st.angular_velocity_body);
        st.T_world_body.linear() = R;
    } else {
        st.T_world_body.linear() =
            Eigen::AngleAxisd(k.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        st.angular_velocity_body = Eigen::Vector3d(0, 0, k.yaw_rate);
        st.angular_acceleration_body = Eigen::Vector3d(0, 0, k.yaw_accel);
    }
    return st;
}

BodyState FlightTrajectory::At(double t) const {
    BodyState st = Motion(t);
    if (tilt_) {
        // α from the analytic ω at t ± h (it would need the snap, which is piecewise).
        const double h = 1e-4;
        Eigen::Matrix3d R;
        Eigen::Vector3d wp, wm;
        Attitude(t + h, Evaluate(t + h), &R, &wp);
        Attitude(t - h, Evaluate(t - h), &R, &wm);
        st.angular_acceleration_body = (wp - wm) / (2.0 * h);
    }
    return st;
}

}  // namespace spanbench::sim
