// Natural cubic spline: second derivatives from the tridiagonal system (Thomas algorithm).
#include "spanbench/sim/spline.hpp"

#include <algorithm>
#include <stdexcept>

namespace spanbench::sim {

CubicSpline::CubicSpline(std::vector<double> s, std::vector<double> y)
    : s_(std::move(s)), y_(std::move(y)) {
    const std::size_t n = s_.size();
    if (n < 2 || y_.size() != n) throw std::invalid_argument("spline needs >= 2 matching knots");
    for (std::size_t i = 1; i < n; ++i) {
        if (!(s_[i] > s_[i - 1])) throw std::invalid_argument("spline knots must increase");
    }
    m_.assign(n, 0.0);
    if (n < 3) return;
    // h_{i-1} m_{i-1} + 2(h_{i-1}+h_i) m_i + h_i m_{i+1} = 6 (Δ_i − Δ_{i-1}), m_0 = m_{n-1} = 0.
    std::vector<double> diag(n, 0.0), rhs(n, 0.0), upper(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = s_[i] - s_[i - 1], h1 = s_[i + 1] - s_[i];
        diag[i] = 2.0 * (h0 + h1);
        upper[i] = h1;
        rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
        if (i > 1) {
            const double w = h0 / diag[i - 1];
            diag[i] -= w * upper[i - 1];
            rhs[i] -= w * rhs[i - 1];
        }
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
    }
}

void CubicSpline::Evaluate(double s, double* y, double* dy, double* ddy, double* dddy) const {
    s = std::clamp(s, s_.front(), s_.back());
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0));
    i = std::min(i, s_.size() - 2);
    const double h = s_[i + 1] - s_[i];
    const double a = (s_[i + 1] - s) / h, b = (s - s_[i]) / h;
    const double m0 = m_[i], m1 = m_[i + 1];
    *y = a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
    if (dy) {
        *dy = (y_[i + 1] - y_[i]) / h - (3.0 * a * a - 1.0) * h / 6.0 * m0 +
              (3.0 * b * b - 1.0) * h / 6.0 * m1;
    }
    if (ddy) *ddy = a * m0 + b * m1;
    if (dddy) *dddy = (m1 - m0) / h;
}

}  // namespace spanbench::sim
