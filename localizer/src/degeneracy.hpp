// How well a scan pins its pose against a target cloud, for the methods that do not carry an
// information matrix of their own (csm, imu_csm, ndt, gicp): the Fisher information of each
// scan point against its target neighbourhood's flat axes (a line pins two directions, a plane
// one, a blob none), summed as H = sum J^T Omega J. Degeneracy after Zhang, Kaess & Singh (2016).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <vector>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

class SpatialHash;

struct Degeneracy {
    /// Translation [m] first, then rotation [rad] (map-frame perturbation, as FrameResult).
    Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
    /// lambda_min / lambda_max of the translation's information with the rotation marginalised
    /// (Schur complement): 1 isotropic, 0 a direction the scan does not constrain at all.
    double translation_ratio = 0.0;
    /// sigma [m] of the translation's weakest direction: 1 / sqrt(lambda_min) (inf: none).
    double translation_sigma_m = std::numeric_limits<double>::infinity();
    Eigen::Matrix<double, 6, 1> weakest_direction = Eigen::Matrix<double, 6, 1>::Zero();
    double weakest_eigenvalue = 0.0;
    int matched = 0;  ///< scan points with a structured neighbourhood
};

class StructureInformation {
  public:
    StructureInformation(const std::vector<Eigen::Vector3f>& target, const IntegrityConfig& config);
    ~StructureInformation();

    /// The information of the scan (points in its own frame) placed at T_target_scan.
    Degeneracy Evaluate(const std::vector<Eigen::Vector3f>& scan,
                        const Eigen::Isometry3d& T_target_scan) const;

  private:
    IntegrityConfig config_;
    std::unique_ptr<SpatialHash> hash_;
};

/// Status from a method's own fitness and its degeneracy: kDegraded when the fit is poor or the
/// translation is degenerate; kLost once nothing fitted for longer than lost_after_s.
class IntegrityMonitor {
  public:
    /// The start pose is known (Sec. V): it counts as a fit at t0.
    IntegrityMonitor(const IntegrityConfig& config, double t0) : config_(config), last_fit_t_(t0) {}
    Status Grade(double t, bool fitted, const Degeneracy& d);
    /// Copies the information's weakest direction into the result.
    static void Report(const Degeneracy& d, FrameResult& r);
    /// The covariance the information implies (its inverse: the registration's Cramer-Rao
    /// bound with every correspondence taken as right); false where it is singular.
    static bool Covariance(const Degeneracy& d, Eigen::Matrix<double, 6, 6>* covariance);

  private:
    IntegrityConfig config_;
    double last_fit_t_;
};

}  // namespace spanbench::localizer
