// Protection levels and the Stanford diagram's counts (loop/integrity.hpp).
#include "spanbench/loop/integrity.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace spanbench::loop {
namespace {

void CheckRisk(double risk) {
    if (!(risk > 0.0 && risk < 1.0)) throw std::invalid_argument("integrity risk not in (0, 1)");
}

double Fraction(int n, int of) { return of > 0 ? double(n) / of : 0.0; }

}  // namespace

double VerticalK(double risk) {
    CheckRisk(risk);
    // Newton on ln erfc(K / sqrt 2) = ln risk: concave and monotone, so it converges from the
    // chi-square start (which lies above the root) in a handful of steps.
    const double target = std::log(risk);
    double k = std::sqrt(-2.0 * target);
    for (int i = 0; i < 50; ++i) {
        const double q = std::erfc(k / std::sqrt(2.0));
        const double slope = -std::sqrt(2.0 / M_PI) * std::exp(-0.5 * k * k) / q;
        const double step = (std::log(q) - target) / slope;
        k -= step;
        if (std::abs(step) < 1e-12) break;
    }
    return k;
}

double HorizontalK(double risk) {
    CheckRisk(risk);
    return std::sqrt(-2.0 * std::log(risk));
}

ProtectionLevels LevelsOf(const Eigen::Matrix3d& p, double risk) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p.topLeftCorner<2, 2>());
    ProtectionLevels pl;
    pl.horizontal_m = HorizontalK(risk) * std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
    pl.vertical_m = VerticalK(risk) * std::sqrt(std::max(0.0, p(2, 2)));
    return pl;
}

void StanfordCounts::Add(double error_m, double level_m, double alert_m) {
    ++frames;
    if (level_m >= alert_m) {
        ++unavailable;
        unavailable_misleading += error_m > level_m;
    } else if (error_m >= alert_m) {
        ++hazardous;
    } else if (error_m > level_m) {
        ++misleading;
    } else {
        ++normal;
    }
}

double StanfordCounts::availability() const { return Fraction(frames - unavailable, frames); }
double StanfordCounts::misleading_rate() const {
    return Fraction(misleading + hazardous + unavailable_misleading, frames);
}
double StanfordCounts::hazardous_rate() const { return Fraction(hazardous, frames); }

void AddFrame(IntegrityResult& r, const Eigen::Vector3d& e, const ProtectionLevels& stated,
              bool lost, const IntegritySettings& s) {
    // A method that says it is lost has raised the alarm: no bound, whatever its covariance.
    const ProtectionLevels pl = lost ? ProtectionLevels{} : stated;
    const double h = e.head<2>().norm(), v = std::abs(e.z());
    r.horizontal.Add(h, pl.horizontal_m, s.horizontal_alert_m);
    r.vertical.Add(v, pl.vertical_m, s.vertical_alert_m);
    r.horizontal_error_m.push_back(h);
    r.horizontal_level_m.push_back(pl.horizontal_m);
    r.vertical_error_m.push_back(v);
    r.vertical_level_m.push_back(pl.vertical_m);
    if (lost) {
        ++r.lost_frames;
    } else if (pl.horizontal_m < s.horizontal_alert_m && pl.vertical_m < s.vertical_alert_m) {
        ++r.ok_frames;
    } else {
        ++r.degraded_frames;
    }
}

}  // namespace spanbench::loop
