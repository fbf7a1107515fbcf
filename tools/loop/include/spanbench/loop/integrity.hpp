// Integrity as aviation navigation defines it (RTCA DO-229; docs/design.md, "Integrity"): each
// frame's protection levels, the bound a method states on its own position error at a chosen
// integrity risk, against the error it made and the operation's alert limits. Every method
// under the same rule: a method without a covariance states no bound (its protection levels
// are infinite, every frame unavailable).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace spanbench::loop {

class JsonWriter;

struct IntegritySettings {
    double risk = 1e-7;               ///< per frame and axis: P(error > PL) the PL allows
    double horizontal_alert_m = 1.0;  ///< HAL: the largest horizontal error tolerated
    double vertical_alert_m = 1.0;    ///< VAL
};

/// K of a normal error: P(|e| > K sigma) = risk (two-sided). 5.33 at 1e-7 (DO-229's K_V).
double VerticalK(double risk);
/// K on the major axis of a 2-D normal error: P(|e| > K sigma_major) <= risk, from the
/// chi-square of 2 dof (exact for a circular error, conservative otherwise). 5.68 at 1e-7.
double HorizontalK(double risk);

struct ProtectionLevels {
    double horizontal_m = std::numeric_limits<double>::infinity();  ///< HPL
    double vertical_m = std::numeric_limits<double>::infinity();    ///< VPL
};
/// HPL = K_H sqrt(largest eigenvalue of the xy block), VPL = K_V sigma_z.
ProtectionLevels LevelsOf(const Eigen::Matrix3d& position_covariance, double risk);

/// One axis's frames in the Stanford diagram's regions (error PE, protection level PL, alert
/// limit AL): normal PE <= PL < AL; misleading PL < PE < AL; hazardously misleading PL < AL <=
/// PE; unavailable PL >= AL (honest but unusable), of which `unavailable_misleading` PE > PL.
struct StanfordCounts {
    int frames = 0;
    int normal = 0, misleading = 0, hazardous = 0, unavailable = 0, unavailable_misleading = 0;
    void Add(double error_m, double level_m, double alert_m);
    /// Frames with PL < AL over all frames (0 without frames).
    double availability() const;
    /// Frames with PE > PL (in any region) over all frames.
    double misleading_rate() const;
    double hazardous_rate() const;
};

/// A run's integrity: both axes' counts, and per scored frame the errors and levels drawn in the
/// Stanford diagram (infinite levels where the method stated none).
struct IntegrityResult {
    IntegritySettings settings;  ///< what the counts were taken with
    StanfordCounts horizontal, vertical;
    std::vector<double> horizontal_error_m, horizontal_level_m;
    std::vector<double> vertical_error_m, vertical_level_m;
    /// The status of every method by one rule: ok when both levels are below their alert
    /// limits, degraded otherwise; lost when the method itself says so.
    int ok_frames = 0, degraded_frames = 0, lost_frames = 0;
};

/// The chi-square distribution's p-quantile with `dof` degrees of freedom (0 < p < 1).
double ChiSquareQuantile(double p, int dof);

/// Bar-Shalom's average-NEES test over `runs` Monte Carlo runs of an n-dof error: the mean
/// NEES per dof lies in [lo, hi] = [chi2_0.025(runs n), chi2_0.975(runs n)] / (runs n) with 95 %
/// probability for a consistent estimator; above: over-confident, below: under-confident.
struct AneesTest {
    double per_dof = 0.0, lo = 0.0, hi = 0.0;
    int runs = 0;
    /// "consistent", "over-confident" or "under-confident".
    const char* verdict() const;
};
AneesTest TestAnees(const std::vector<double>& nees_per_dof, int dof);

/// report.json's `integrity` object of one method: the risk, the frames, ok frames and each
/// axis's Stanford counts and rates.
void WriteIntegrity(JsonWriter& j, const IntegrityResult& result);

/// Adds one scored frame (`error` = estimate - truth, map frame); a lost frame states no bound.
void AddFrame(IntegrityResult& result, const Eigen::Vector3d& error, const ProtectionLevels& pl,
              bool lost, const IntegritySettings& settings);

}  // namespace spanbench::loop
