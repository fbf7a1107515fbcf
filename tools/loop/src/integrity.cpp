// Protection levels and the Stanford diagram's counts (loop/integrity.hpp).
#include "spanbench/loop/integrity.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "spanbench/loop/json.hpp"

namespace spanbench::loop {
namespace {

void CheckRisk(double risk) {
    if (!(risk > 0.0 && risk < 1.0)) throw std::invalid_argument("integrity risk not in (0, 1)");
}

double Fraction(int n, int of) { return of > 0 ? double(n) / of : 0.0; }

void Stanford(JsonWriter& j, const char* key, const StanfordCounts& c, double alert_m) {
    j.Key(key).BeginObject().Key("alert_m").Number(alert_m);
    j.Key("normal").Integer(c.normal).Key("misleading").Integer(c.misleading);
    j.Key("hazardous").Integer(c.hazardous).Key("unavailable").Integer(c.unavailable);
    j.Key("unavailable_misleading").Integer(c.unavailable_misleading);
    j.Key("availability").Number(c.availability());
    j.Key("misleading_rate").Number(c.misleading_rate());
    j.Key("hazardous_rate").Number(c.hazardous_rate()).EndObject();
}

// The regularized lower incomplete gamma function P(a, x): its series below a + 1, Lentz's
// continued fraction of Q = 1 - P above (both converge fast there).
double GammaP(double a, double x) {
    if (x <= 0.0) return 0.0;
    const double log_front = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 1000 && std::abs(term) > 1e-16 * std::abs(sum); ++n) {
            term *= x / (a + n);
            sum += term;
        }
        return sum * std::exp(log_front);
    }
    const double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        d = std::abs(d) < tiny ? tiny : d;
        c = b + an / c;
        c = std::abs(c) < tiny ? tiny : c;
        d = 1.0 / d;
        const double step = d * c;
        h *= step;
        if (std::abs(step - 1.0) < 1e-16) break;
    }
    return 1.0 - std::exp(log_front) * h;
}

}  // namespace

double ChiSquareQuantile(double p, int dof) {
    if (!(p > 0.0 && p < 1.0) || dof < 1) throw std::invalid_argument("chi-square quantile");
    // Bisection on the CDF P(k/2, x/2): monotone, so 200 halvings reach double precision.
    double lo = 0.0, hi = dof + 20.0 * std::sqrt(2.0 * dof) + 50.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (GammaP(0.5 * dof, 0.5 * mid) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

const char* AneesTest::verdict() const {
    if (per_dof > hi) return "over-confident";
    if (per_dof < lo) return "under-confident";
    return "consistent";
}

AneesTest TestAnees(const std::vector<double>& nees_per_dof, int dof) {
    AneesTest t;
    t.runs = static_cast<int>(nees_per_dof.size());
    if (t.runs == 0) throw std::invalid_argument("ANEES of no run");
    for (double x : nees_per_dof) t.per_dof += x / t.runs;
    const int k = t.runs * dof;
    t.lo = ChiSquareQuantile(0.025, k) / k;
    t.hi = ChiSquareQuantile(0.975, k) / k;
    return t;
}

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

void WriteIntegrity(JsonWriter& j, const IntegrityResult& r) {
    j.Key("integrity").BeginObject().Key("risk").Number(r.settings.risk);
    j.Key("frames").Integer(r.horizontal.frames).Key("ok_frames").Integer(r.ok_frames);
    Stanford(j, "horizontal", r.horizontal, r.settings.horizontal_alert_m);
    Stanford(j, "vertical", r.vertical, r.settings.vertical_alert_m);
    j.EndObject();
}

}  // namespace spanbench::loop
