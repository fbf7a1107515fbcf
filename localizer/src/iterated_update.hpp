// secant_plus's scan update: an iterated EKF (FAST-LIO2, Xu et al. 2022, Sec. IV-C) on the
// error state with wire point-to-curve and tower point-to-plane residuals.
#pragma once

#include <vector>

#include "eskf.hpp"
#include "wire_index.hpp"
#include "wire_residuals.hpp"

namespace spanbench::localizer {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// What the update matches against, built once per map. Its map-error groups (each a 3-D
/// offset of the map, Schmidt consider parameters 3g..3g+2): wire k is group k, the tower
/// cloud inside tower box b (grown by 2 m) group wires + b, the rest of the cloud the last.
/// Each wire also has two estimated shape states (WireShape) when shape_prior is not empty.
struct MapFeatures {
    MapFeatures(const PriorMap& map, const WireAidConfig& config);
    std::vector<WireCurve> wires;
    TowerPlanes planes;
    std::vector<TowerBox> boxes;
    WireIndex index;  ///< which wires a point can gate against (exact, for speed)
    /// Per wire, the prior covariance of its shape (WireAidConfig::sag_temperature_sigma_k);
    /// empty when the config has none.
    std::vector<Eigen::Matrix2d> shape_prior;
    double cloud_voxel_m = 0.0;  ///< the map cloud's voxel (its points' spacing)

    int groups() const { return int(wires.size() + boxes.size()) + 1; }
    /// The group of a tower-cloud point at p.
    int CloudGroup(const Eigen::Vector3d& p) const;
    /// The first tower box that holds p once grown by grow_m on every side; -1 for none.
    int BoxNear(const Eigen::Vector3d& p, double grow_m) const;
    /// The map-error sigma of a group: map_sigma_m for a wire, cloud_sigma_m for the cloud.
    double Sigma(int group, const WireAidConfig& config) const;
};

/// A scan point in the IMU (body) frame and its own noise.
struct BodyPoint {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double variance = 0.0;  ///< [m^2] isotropic: range noise plus beam footprint
};

/// Every point's best gated wire at x (wire_of -1: none), its residual and noise; hits in order.
struct WireMatches {
    std::vector<CurveResidual> res;
    std::vector<Eigen::Matrix2d> noises;
    std::vector<int> wire_of, hits;
};

/// Range noise plus the footprint of the beam at `range_m`.
double PointVariance(const WireAidConfig& config, double range_m);

/// The map columns the filter carries beside its 15 states, in the order of its C: the consider
/// offsets (3 per group, when they persist), then the wires' shapes (2 per wire, estimated).
/// P is their joint covariance; its consider block stays sigma^2 I (never updated).
struct ShapeStates {
    int consider_cols = 0;
    bool estimated = true;        ///< false: the shapes are consider parameters too (no gain)
    std::vector<WireShape> mean;  ///< per wire (empty: no shape states)
    Eigen::MatrixXd P;            ///< (consider_cols + 2 wires)^2
    Eigen::Matrix2d Cov(std::size_t wire) const {
        const Eigen::Index at = consider_cols + 2 * Eigen::Index(wire);
        return P.block<2, 2>(at, at);
    }
    /// The prior: zero shapes with the map's prior covariance, independent of the offsets.
    static ShapeStates Prior(const MapFeatures& map, const WireAidConfig& config,
                             int consider_cols);
};

/// The best gated wire of each point at x, with S_points[i] its predicted world covariance and
/// radii[i] its wire-index reach (Mahalanobis gate wire_gate_chi2, plus the shape covariance).
WireMatches MatchWires(const NominalState& x, const std::vector<BodyPoint>& pts,
                       const std::vector<Eigen::Matrix3d>& S_points,
                       const std::vector<double>& radii, const MapFeatures& map,
                       const ShapeStates& shapes, const WireAidConfig& c);

struct UpdateResult {
    NominalState x;
    Matrix15d P = Matrix15d::Zero();
    Matrix15Xd C;        ///< cross-covariance with the consider offsets, then the shapes
    ShapeStates shapes;  ///< the shapes' posterior
    Matrix6d information = Matrix6d::Zero();  ///< H^T W H over (dp, dtheta), last iteration
    int wire_points = 0, tower_points = 0, iterations = 0;
};

struct UpdateConfig {
    const WireAidConfig& measurement;
    int max_iterations;
    double convergence_m, convergence_rad;
};

/// Gates from the predicted covariance (Mahalanobis on each residual), robust (Huber) weights,
/// re-linearised until the step is below the convergence thresholds. The map errors of the
/// groups seen are Schmidt consider parameters, each ~ N(0, sigma^2 I) (MapFeatures::Sigma): C_pred
/// (15 x 3 groups, or 15 x 0 for none) is their cross-covariance with the error state, zero
/// for a map error drawn afresh in this scan; the result's C is the posterior one. A group
/// with sigma 0 is exact and its columns of C stay as they are. The shapes are estimated with
/// the state (every estimated column takes the optimal gain, the consider ones none) or, when
/// ShapeStates::estimated is false, considered like the offsets; the curves are moved by their
/// means, and a shape's covariance widens the gate. Before iterating, a tower search
/// (tower_search.hpp) may move the first linearisation point, or leave the tower points out
/// while two of its basins fit alike.
UpdateResult IteratedUpdate(const NominalState& x_pred, const Matrix15d& P_pred,
                            const Matrix15Xd& C_pred, const ShapeStates& shapes,
                            const std::vector<BodyPoint>& points, const MapFeatures& map,
                            const UpdateConfig& config);

}  // namespace spanbench::localizer
