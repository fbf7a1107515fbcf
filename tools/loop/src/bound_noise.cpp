// The simulator's return error, per return (bound_noise.hpp).
#include "spanbench/loop/bound_noise.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace spanbench::loop {

BeamGeometry BeamOf(const Eigen::Vector3d& p_s, const Eigen::Matrix3d& R_world_lidar,
                    double sigma_m) {
    BeamGeometry b;
    b.range_m = p_s.norm();
    b.sigma_m = sigma_m;
    const Eigen::Vector3d d = b.range_m > 0.0 ? Eigen::Vector3d(p_s / b.range_m) : p_s;
    // d_s = (cos_el·cos_az, −cos_el·sin_az, sin_el); e_az, e_el as CastFootprint spans them.
    const double cos_el = std::hypot(d.x(), d.y()), sin_el = d.z();
    const double c = cos_el > 1e-12 ? d.x() / cos_el : 1.0;
    const double s = cos_el > 1e-12 ? -d.y() / cos_el : 0.0;
    b.d = R_world_lidar * d;
    b.e_az = R_world_lidar * Eigen::Vector3d(-s, -c, 0.0);
    b.e_el = R_world_lidar * Eigen::Vector3d(-sin_el * c, sin_el * s, cos_el);
    return b;
}

double ReturnSigma(double range_noise_sigma_m, const sim::ReturnEffectsConfig& effects,
                   double intensity, double range_m, double energy_reference_range_m) {
    if (effects.range_noise_reference_energy <= 0.0) return range_noise_sigma_m;
    const double q = energy_reference_range_m / std::max(range_m, 1e-3);
    const double energy = std::max(intensity, 0.0) / 100.0 * q * q;
    return range_noise_sigma_m * sim::RangeNoiseFactor(effects, energy);
}

double MinEnergyShare(double min_return_energy, double albedo, double range_m,
                      double energy_reference_range_m) {
    const double q = energy_reference_range_m / std::max(range_m, 1e-3);
    return albedo > 0.0 ? min_return_energy / (albedo * q * q) : 0.0;
}

double PlaneResidualVariance(const BeamGeometry& beam, const std::vector<sim::SubRay>& footprint,
                             const Eigen::Vector3d& n, double extinction_per_m) {
    const double nd = n.dot(beam.d);
    double var = beam.sigma_m * beam.sigma_m * nd * nd;
    if (extinction_per_m > 0.0) var += nd * nd / (extinction_per_m * extinction_per_m);
    // The floor. The simulator places the return at the energy-weighted mean of its sub-rays'
    // ranges (FormReturns); across a plane inclined to the beam those ranges spread by
    // r·(n·δ_k)/(n·d) (δ_k the sub-ray's angular offset), i.e. by r·(n·δ_k) along n. Their mean
    // is deterministic on an exact plane, so the noise along n alone, σ²(n·d)², would give a
    // grazing return unbounded information; a return cannot tell the plane's normal offset more
    // finely than the spread of the footprint it averages over, r²·Var_w(n·δ_k), which is taken
    // as the floor (single-ray mode: none beyond 0.1 mm, a numerical guard).
    double floor = 1e-8;
    if (footprint.size() > 1) {
        double sw = 0.0, m1 = 0.0, m2 = 0.0;
        for (const sim::SubRay& k : footprint) {
            const double x = beam.range_m * n.dot(k.h_rad * beam.e_az + k.v_rad * beam.e_el);
            sw += k.weight, m1 += k.weight * x, m2 += k.weight * x * x;
        }
        if (sw > 0.0) floor = std::max(floor, m2 / sw - (m1 / sw) * (m1 / sw));
    }
    return std::max(var, floor);
}

Eigen::Matrix2d WireResidualCovariance(const BeamGeometry& beam,
                                       const std::vector<sim::SubRay>& footprint,
                                       const Eigen::Vector3d& tangent, double radius_m,
                                       const Eigen::Vector3d& n1, const Eigen::Vector3d& n2,
                                       double min_energy_share, Eigen::Vector2d* mean) {
    if (mean) mean->setZero();
    const Eigen::Vector3d t = tangent.normalized(), d = beam.d;
    const double cos_b = t.dot(d), sin_b = t.cross(d).norm();
    if (sin_b < 1e-3) return 1e6 * Eigen::Matrix2d::Identity();  // along the wire: no use
    // In the wire's normal plane: m̂ the beam's projection, ê across both.
    const Eigen::Vector3d m = (d - cos_b * t) / sin_b;
    const Eigen::Vector3d t_img = (t - cos_b * d).normalized();
    const Eigen::Vector3d e = d.cross(t_img);
    const double R = std::max(radius_m, 1e-4), r = beam.range_m;
    // Sub-ray k's offset at range r: u_k across the wire's image, a_k along it. With the wire
    // crossing the footprint at c (across), sub-rays |u_k − c| < R hit its surface at impact
    // parameter b = u_k − c: range r + a_k·cotβ − √(R² − b²)/sinβ, energy ∝ w_k·√(1 − b²/R²)
    // (cos of incidence, sinβ·√(1 − b²/R²)). The point lies on the axis at the weighted mean
    // range: in the normal plane (r̄ − r)·sinβ along m̂ and −c along ê. c is uniform over where
    // the hits' energy share Σ w_k·cos reaches the detection threshold (FormReturns).
    std::vector<double> u, a, w;
    for (const sim::SubRay& k : footprint) {
        const Eigen::Vector3d off = r * (k.h_rad * beam.e_az + k.v_rad * beam.e_el);
        u.push_back(off.dot(e)), a.push_back(off.dot(t_img)), w.push_back(k.weight);
    }
    const double lo = *std::min_element(u.begin(), u.end()) - R;
    const double hi = *std::max_element(u.begin(), u.end()) + R;
    const int steps = 512;
    double n = 0.0, sD = 0.0, sC = 0.0, sDD = 0.0, sCC = 0.0, sDC = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double c = lo + (i + 0.5) * (hi - lo) / steps;
        double sw = 0.0, sd = 0.0;
        for (std::size_t k = 0; k < u.size(); ++k) {
            const double b = u[k] - c;
            if (std::abs(b) >= R) continue;
            const double depth = std::sqrt(R * R - b * b);
            const double wk = w[k] * depth / R;
            sw += wk, sd += wk * (a[k] * cos_b - depth);
        }
        if (!(sw > 0.0) || sw * sin_b < min_energy_share) continue;
        const double D = sd / sw, X = -c;  // the point is −c across from the wire
        n += 1.0, sD += D, sC += X, sDD += D * D, sCC += X * X, sDC += D * X;
    }
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();  // (m̂, ê)
    if (n > 0.0) {
        C(0, 0) = sDD / n - (sD / n) * (sD / n);
        C(1, 1) = sCC / n - (sC / n) * (sC / n);
        C(0, 1) = C(1, 0) = sDC / n - (sD / n) * (sC / n);
    }
    C(0, 0) += beam.sigma_m * beam.sigma_m * sin_b * sin_b;
    C.diagonal().array() += 1e-8;  // 0.1 mm: a numerical guard
    Eigen::Matrix2d B;
    B << n1.dot(m), n1.dot(e), n2.dot(m), n2.dot(e);
    if (mean && n > 0.0) *mean = B * Eigen::Vector2d(sD / n, sC / n);
    return B * C * B.transpose();
}

}  // namespace spanbench::loop
