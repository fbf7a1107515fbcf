// Point-to-structure information and the status grading built on it (degeneracy.hpp).
#include "degeneracy.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "spatial_hash.hpp"

namespace spanbench::localizer {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

// Omega of one neighbourhood: 1/(lambda + sigma^2) along each flat principal axis (an axis is
// flat below flat_ratio of the largest spread), nothing along the spread-out ones.
bool NeighbourhoodOmega(const Eigen::Matrix3d& cov, const IntegrityConfig& c,
                        Eigen::Matrix3d* omega) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // ascending
    const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);
    omega->setZero();
    bool any = false;
    for (int i = 0; i < 3; ++i) {
        if (ev[i] >= c.flat_ratio * ev[2]) continue;
        const Eigen::Vector3d u = es.eigenvectors().col(i);
        *omega += u * u.transpose() / (ev[i] + c.noise_sigma_m * c.noise_sigma_m);
        any = true;
    }
    return any;
}

}  // namespace

StructureInformation::StructureInformation(const std::vector<Eigen::Vector3f>& target,
                                           const IntegrityConfig& config)
    : config_(config), hash_(std::make_unique<SpatialHash>(target, config.structure_radius_m)) {}

StructureInformation::~StructureInformation() = default;

Degeneracy StructureInformation::Evaluate(const std::vector<Eigen::Vector3f>& scan,
                                          const Eigen::Isometry3d& T_target_scan) const {
    Degeneracy d;
    if (scan.empty()) return d;
    const std::size_t stride =
        std::max<std::size_t>(1, scan.size() / std::max(1, config_.max_points));
    for (std::size_t i = 0; i < scan.size(); i += stride) {
        const Eigen::Vector3d q = T_target_scan * scan[i].cast<double>();
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
        int n = 0;
        hash_->ForEachNear(q.cast<float>(), config_.structure_radius_m,
                           [&](int, const Eigen::Vector3f& t) {
                               const Eigen::Vector3d p = t.cast<double>();
                               mean += p, second += p * p.transpose(), ++n;
                           });
        if (n < config_.min_neighbours) continue;
        mean /= n;
        Eigen::Matrix3d omega;
        if (!NeighbourhoodOmega(second / n - mean * mean.transpose(), config_, &omega)) continue;
        Eigen::Matrix<double, 3, 6> J;  // d(q)/d(delta t, delta theta), R_true = Exp(dtheta) R
        J.leftCols<3>().setIdentity();
        J.rightCols<3>() = -Skew(q - T_target_scan.translation());
        d.information += J.transpose() * omega * J;
        ++d.matched;
    }
    if (d.matched == 0) return d;
    const Eigen::Matrix3d Htt = d.information.topLeftCorner<3, 3>();
    const Eigen::Matrix3d Htr = d.information.topRightCorner<3, 3>();
    const Eigen::Matrix3d Hrr = d.information.bottomRightCorner<3, 3>();
    // Marginalise the rotation (pseudo-inverse: a free rotation adds nothing to the translation).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> er(Hrr);
    Eigen::Matrix3d Hrr_pinv = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) {
        if (er.eigenvalues()[i] > 1e-9 * std::max(1.0, er.eigenvalues()[2])) {
            Hrr_pinv += er.eigenvectors().col(i) * er.eigenvectors().col(i).transpose() /
                        er.eigenvalues()[i];
        }
    }
    const Eigen::Matrix3d S = Htt - Htr * Hrr_pinv * Htr.transpose();
    const Eigen::Vector3d es = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvalues();
    d.translation_ratio = es[2] > 0.0 ? std::max(0.0, es[0]) / es[2] : 0.0;
    d.translation_sigma_m =
        es[0] > 0.0 ? 1.0 / std::sqrt(es[0]) : std::numeric_limits<double>::infinity();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eh(d.information);
    d.weakest_eigenvalue = eh.eigenvalues()[0];
    d.weakest_direction = eh.eigenvectors().col(0);
    return d;
}

Status IntegrityMonitor::Grade(double t, bool fitted, const Degeneracy& d) {
    if (fitted) last_fit_t_ = t;
    if (!fitted && t - last_fit_t_ > config_.lost_after_s) return Status::kLost;
    const bool degenerate = d.translation_ratio < config_.degenerate_ratio &&
                            d.translation_sigma_m > config_.degenerate_sigma_m;
    return fitted && !degenerate ? Status::kOk : Status::kDegraded;
}

void IntegrityMonitor::Report(const Degeneracy& d, FrameResult& r) {
    r.weakest_direction = d.weakest_direction;
    r.weakest_eigenvalue = d.weakest_eigenvalue;
}

bool IntegrityMonitor::Covariance(const Degeneracy& d, Eigen::Matrix<double, 6, 6>* covariance) {
    // Relative to the largest eigenvalue: a direction 1e-9 as informed is no information.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(d.information);
    const auto& l = es.eigenvalues();
    if (!(l(0) > 1e-9 * l(5))) return false;
    *covariance = es.eigenvectors() * l.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
    return true;
}

}  // namespace spanbench::localizer
