// secant_plus's scan update: an iterated EKF (FAST-LIO2, Xu et al. 2022, Sec. IV-C) on the
// error state with wire point-to-curve and tower point-to-plane residuals.
#pragma once

#include <vector>

#include "eskf.hpp"
#include "wire_residuals.hpp"

namespace spanbench::localizer {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// What the update matches against, built once per map.
struct MapFeatures {
    MapFeatures(const PriorMap& map, const WireAidConfig& config);
    std::vector<WireCurve> wires;
    TowerPlanes planes;
};

/// A scan point in the IMU (body) frame and its own noise.
struct BodyPoint {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double variance = 0.0;  ///< [m^2] isotropic: range noise plus beam footprint
};

/// Range noise plus the footprint of the beam at `range_m`.
double PointVariance(const WireAidConfig& config, double range_m);

struct UpdateResult {
    NominalState x;
    Matrix15d P = Matrix15d::Zero();
    Matrix6d information = Matrix6d::Zero();  ///< H^T W H over (dp, dtheta), last iteration
    int wire_points = 0, tower_points = 0, iterations = 0;
};

struct UpdateConfig {
    const WireAidConfig& measurement;
    int max_iterations;
    double convergence_m, convergence_rad;
};

/// Gates from the predicted covariance (Mahalanobis on each residual), robust (Huber) weights,
/// re-linearised until the step is below the convergence thresholds.
UpdateResult IteratedUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                            const std::vector<BodyPoint>& points, const MapFeatures& map,
                            const UpdateConfig& config);

}  // namespace spanbench::localizer
