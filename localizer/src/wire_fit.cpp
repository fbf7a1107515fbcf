// Least-squares polynomial reconstruction of one wire, Sec. III-B, Eq. (1)-(7).
#include "spanbench/localizer/wire_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace spanbench::localizer {
namespace {

// Eq. (6)-(7): A = (X^T X)^-1 X^T Y with phi_k(u) = u^k; returns the RMS deviation S, Eq. (4).
double FitDegree(const Eigen::VectorXd& u, const Eigen::VectorXd& z, int degree,
                 std::vector<double>* coefficients) {
    const int m = static_cast<int>(u.size());
    Eigen::MatrixXd X(m, degree + 1);
    X.col(0).setOnes();
    for (int k = 1; k <= degree; ++k) X.col(k) = X.col(k - 1).cwiseProduct(u);
    const Eigen::VectorXd A = (X.transpose() * X).ldlt().solve(X.transpose() * z);
    coefficients->assign(A.data(), A.data() + A.size());
    return std::sqrt((X * A - z).squaredNorm() / m);
}

// Picks the degree: the first with S < E_T; failing that, the first after which two more
// degrees gain less than `min_relative_gain` each (S has converged); failing that, the last.
int PickDegree(const std::vector<double>& s, const WireFitConfig& c) {
    const int n = static_cast<int>(s.size());
    for (int k = 0; k < n; ++k) {
        if (s[k] < c.error_threshold_m) return k;
    }
    for (int k = 0; k + 2 < n; ++k) {
        const double floor = (1.0 - c.min_relative_gain) * s[k];
        if (s[k + 1] >= floor && s[k + 2] >= floor) return k;
    }
    return n - 1;
}

}  // namespace

WireFitResult FitWire(const std::vector<Eigen::Vector3d>& points, const WireFitConfig& config) {
    WireFitResult out;
    const int m = static_cast<int>(points.size());
    if (m < config.max_degree + 2 || m < 4) {
        out.message = "too few points (" + std::to_string(m) + ")";
        return out;
    }
    // End points by distance: the extremes along the principal horizontal direction.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points) mean += p.head<2>();
    mean /= m;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& p : points) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    Eigen::Vector2d axis = eig.eigenvectors().col(1);
    if (axis.y() < 0.0 || (axis.y() == 0.0 && axis.x() < 0.0)) axis = -axis;
    int ia = 0, ib = 0;
    for (int i = 0; i < m; ++i) {
        const double t = axis.dot(points[i].head<2>());
        if (t < axis.dot(points[ia].head<2>())) ia = i;
        if (t > axis.dot(points[ib].head<2>())) ib = i;
    }
    WireModel& w = out.model;
    w.end_a = points[ia].cast<float>();
    w.end_b = points[ib].cast<float>();
    if ((w.end_b - w.end_a).head<2>().norm() < 1e-3f) {
        out.message = "no horizontal extent";
        return out;
    }
    const double yaw = w.yaw();  // Eq. (1)
    // Eq. (2): into the vertical plane; the abscissa is y'.
    Eigen::VectorXd y(m), z(m);
    for (int i = 0; i < m; ++i) {
        y[i] = RotateToWirePlane(yaw, points[i].head<2>()).y();
        z[i] = points[i].z();
    }
    const double y0 = y.minCoeff(), y1 = y.maxCoeff();
    // The stored curve end points are floats; normalize with exactly what is stored.
    w.curve_a.x() = static_cast<float>(y0);
    w.curve_b.x() = static_cast<float>(y1);
    const double fy0 = w.curve_a.x(), fy1 = w.curve_b.x();
    const Eigen::VectorXd u = ((2.0 * y).array() - fy0 - fy1) / (fy1 - fy0);
    std::vector<std::vector<double>> coeffs(config.max_degree + 1);
    for (int k = 0; k <= config.max_degree; ++k) {
        out.errors_per_degree.push_back(FitDegree(u, z, k, &coeffs[k]));  // Eq. (3)-(7)
    }
    const int k = PickDegree(out.errors_per_degree, config);
    w.coefficients = coeffs[k];
    w.fit_error_m = out.errors_per_degree[k];
    w.curve_a.y() = static_cast<float>(w.Height(fy0));
    w.curve_b.y() = static_cast<float>(w.Height(fy1));
    out.ok = true;
    return out;
}

}  // namespace spanbench::localizer
