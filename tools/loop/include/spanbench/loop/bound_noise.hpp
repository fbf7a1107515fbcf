// The bound's measurement model, the simulator's (sim/src/lidar_firing.cpp, returns.cpp): a
// return lies on its beam's central axis at the energy-weighted mean range of the footprint's
// sub-rays that hit, plus range noise σ_r·f along the beam (f the SNR factor of its echo's
// energy, return_effects.cpp). Its position error is therefore σ_r·f along the beam and, across
// it, where in the footprint the target was hit.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/sim/return_effects.hpp"
#include "spanbench/sim/returns.hpp"

namespace spanbench::loop {

/// One return's beam in the world: unit axis d and the footprint's azimuth and elevation
/// directions (orthonormal, as CastFootprint spans the sub-rays), its range and σ_r·f.
struct BeamGeometry {
    Eigen::Vector3d d = Eigen::Vector3d::UnitX();
    Eigen::Vector3d e_az = Eigen::Vector3d::UnitY(), e_el = Eigen::Vector3d::UnitZ();
    double range_m = 0.0;
    double sigma_m = 0.0;  ///< range noise σ_r·f of this return
};

/// The beam of a return at sensor-frame point `p_s` (lidar_firing.cpp's d_s, e_az, e_el for the
/// azimuth and elevation of p_s) rotated into the world by `R_world_lidar`.
BeamGeometry BeamOf(const Eigen::Vector3d& p_s, const Eigen::Matrix3d& R_world_lidar,
                    double sigma_m);

/// σ_r·f of a return: the SNR factor (RangeNoiseFactor) of its echo energy, recovered from what
/// the simulator records, intensity = 100·Σ w·ρ·cosθ and E = Σ w·ρ·cosθ·(reference / r)².
double ReturnSigma(double range_noise_sigma_m, const sim::ReturnEffectsConfig& effects,
                   double intensity, double range_m, double energy_reference_range_m);

/// Variance of a plane return's residual along the face normal n: σ²(n·d)² (+ the crowns' free
/// path (n·d)²/μ² for a porous crown's volume echo, `extinction_per_m` > 0), floored at the
/// footprint's spread along n, r²·Var_w(n·δ_k) (see bound_noise.cpp).
double PlaneResidualVariance(const BeamGeometry& beam, const std::vector<sim::SubRay>& footprint,
                             const Eigen::Vector3d& n, double extinction_per_m = 0.0);

/// Covariance of a wire return's residual across the true wire (tangent t, radius R) along the
/// two normals (n1, n2): the range noise along the beam, and where the wire crossed the
/// footprint (uniform over the across-wire offsets at which some sub-ray hits it, the surface
/// depth and the sub-rays' along-wire offsets folding into the range). Single-ray footprints
/// ({SubRay{}}) leave the impact parameter within the wire's radius. A crossing is detected when
/// its hits' share Σ w_k·cosθ_k of the footprint's energy reaches `min_energy_share` (the
/// threshold over ρ·(reference / r)²: the outer sub-rays alone fail at long range). The
/// covariance is about the
/// mean residual, `mean` if given (the surface lies about π/4·R in front of the axis): an
/// estimator that knows the model subtracts it, so it is no error the bound counts.
Eigen::Matrix2d WireResidualCovariance(const BeamGeometry& beam,
                                       const std::vector<sim::SubRay>& footprint,
                                       const Eigen::Vector3d& t, double radius_m,
                                       const Eigen::Vector3d& n1, const Eigen::Vector3d& n2,
                                       double min_energy_share = 0.0,
                                       Eigen::Vector2d* mean = nullptr);

/// `min_energy_share` of a return of albedo ρ at range r: E_min / (ρ·(reference / r)²).
double MinEnergyShare(double min_return_energy, double albedo, double range_m,
                      double energy_reference_range_m);

}  // namespace spanbench::loop
