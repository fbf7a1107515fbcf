// Natural cubic spline y(s) through knots (s_i, y_i): C² with analytic derivatives.
#pragma once

#include <vector>

namespace spanbench::sim {

class CubicSpline {
  public:
    CubicSpline() = default;
    /// Knots strictly increasing, at least 2. Throws std::invalid_argument otherwise.
    CubicSpline(std::vector<double> s, std::vector<double> y);

    /// Value and first three derivatives at s (clamped to the knot range).
    void Evaluate(double s, double* y, double* dy = nullptr, double* ddy = nullptr,
                  double* dddy = nullptr) const;
    double operator()(double s) const {
        double y = 0.0;
        Evaluate(s, &y);
        return y;
    }
    double front() const { return s_.front(); }
    double back() const { return s_.back(); }

  private:
    std::vector<double> s_, y_, m_;  ///< m_: second derivatives at the knots
};

}  // namespace spanbench::sim
