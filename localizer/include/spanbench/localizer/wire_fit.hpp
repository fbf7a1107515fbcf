// Parametric reconstruction of one wire, Sec. III-B, Eq. (1)-(7).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

struct WireFitConfig {
    /// The degree stops rising once the RMS deviation S (Eq. (4)) is below this [m]. It is the
    /// paper's E_T in role only: Sec. III-B fits with E_T = 0.001; 0.1 is the value Sec. V
    /// lists among its parameters (without saying which threshold). Scanned wires carry
    /// centimetres of range noise, so S levels off far above 1 mm: with 0.001 only the
    /// convergence test below would ever stop the degree. Fits of exact curves (tests) pass
    /// a smaller value.
    double error_threshold_m = 0.1;
    int max_degree = 9;  ///< 10 coefficients = 120 bytes, the paper's upper bound
    /// Also stop when one more degree lowers S by less than this fraction (S has converged:
    /// with sensor noise S levels off at the noise, above a small E_T).
    double min_relative_gain = 0.02;
};

struct WireFitResult {
    WireModel model;
    bool ok = false;
    std::vector<double> errors_per_degree;  ///< S for degree 0, 1, ... (Fig. 4)
    std::string message;                    ///< why not ok
};

/// Fits z = f(y') to the points of one wire: end points by distance, yaw by Eq. (1), rotation
/// by Eq. (2), least squares by Eq. (6)-(7) of rising degree until S < E_T.
WireFitResult FitWire(const std::vector<Eigen::Vector3d>& points, const WireFitConfig& config);

}  // namespace spanbench::localizer
