// report.md's distribution over the grid points (report_distribution.hpp): what a sweep over
// sampled worlds is read by, the median to the worst, with the worst points named.
#include "report_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "report_text.hpp"

namespace spanbench::loop {

Quantiles QuantilesOf(std::vector<double> v) {
    Quantiles q;
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    q.count = static_cast<int>(v.size());
    if (v.empty()) return q;
    std::sort(v.begin(), v.end());
    // Linear interpolation between order statistics (numpy's default, type 7).
    const auto at = [&](double p) {
        const double h = p * double(v.size() - 1);
        const std::size_t lo = std::size_t(std::floor(h));
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
    };
    q.median = at(0.5), q.p90 = at(0.9), q.p95 = at(0.95), q.worst = v.back();
    return q;
}

void DistributionTable(std::ostringstream& o, const std::vector<YAML::Node>& runs,
                       const std::vector<double>& map_recall) {
    constexpr std::size_t kMinPoints = 4;
    if (runs.size() < kMinPoints) return;
    std::vector<std::string> methods;  // in first-seen order
    for (const YAML::Node& r : runs) {
        for (const auto& kv : r["methods"]) {
            const std::string m = kv.first.as<std::string>();
            if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
        }
    }
    o << "Distribution over the " << runs.size()
      << " grid points (median / 90th / 95th percentile / worst; ATE within 0.5 m and never "
         "lost: points meeting both):\n\n"
         "| method | ATE mean [m] | along-span rms / bound | lost frames | within 0.5 m, never "
         "lost |\n|---|---|---|---|---|\n";
    const auto cells = [](const Quantiles& q, const char* fmt) {
        return NumberOrDash(q.median, fmt) + " / " + NumberOrDash(q.p90, fmt) + " / " +
               NumberOrDash(q.p95, fmt) + " / " + NumberOrDash(q.worst, fmt);
    };
    for (const std::string& m : methods) {
        std::vector<double> ate, ratio, lost;
        int good = 0, n = 0;
        for (const YAML::Node& r : runs) {
            const YAML::Node v = r["methods"][m];
            if (!v) continue;
            ++n;
            const double a = ReportNumber(v["ate_m"]["all"]["mean"]),
                         l = ReportNumber(v["lost_frames"]);
            ate.push_back(a), lost.push_back(l), ratio.push_back(ReportNumber(v["bound_ratio"]));
            good += a <= 0.5 && l == 0;
        }
        o << "| " << m << " | " << cells(QuantilesOf(ate), "%.3g") << " | "
          << cells(QuantilesOf(ratio), "%.3g") << " | " << cells(QuantilesOf(lost), "%.0f") << " | "
          << good << " of " << n << " |\n";
    }
    o << "\n";
    if (!map_recall.empty()) {
        const Quantiles q = QuantilesOf(map_recall);
        // The low end is what fails: the median, the 10th and 5th percentiles, the worst.
        std::vector<double> neg;
        for (double r : map_recall) neg.push_back(-r);
        const Quantiles low = QuantilesOf(neg);
        o << "Map wire/tower separation recall over the " << q.count << " maps: median "
          << NumberOrDash(q.median, "%.3f") << ", 10th percentile "
          << NumberOrDash(-low.p90, "%.3f") << ", 5th " << NumberOrDash(-low.p95, "%.3f")
          << ", worst " << NumberOrDash(-low.worst, "%.3f") << ".\n\n";
    }
    // The worst points per method, to re-run alone (spanbench run ... with that grid point).
    constexpr std::size_t kWorst = 5;
    o << "Worst grid points (ATE mean; where the method first lost track, and why):\n\n"
         "| method | grid point | ATE mean [m] | lost | first lost |\n|---|---|---|---|---|\n";
    for (const std::string& m : methods) {
        std::vector<std::pair<double, const YAML::Node*>> by_ate;
        for (const YAML::Node& r : runs) {
            if (r["methods"][m])
                by_ate.emplace_back(ReportNumber(r["methods"][m]["ate_m"]["all"]["mean"]), &r);
        }
        std::sort(by_ate.begin(), by_ate.end(), [](const auto& a, const auto& b) {
            return (std::isfinite(a.first) ? a.first : 1e300) >
                   (std::isfinite(b.first) ? b.first : 1e300);
        });
        for (std::size_t k = 0; k < std::min(kWorst, by_ate.size()); ++k) {
            const YAML::Node& r = *by_ate[k].second;
            const YAML::Node v = r["methods"][m];
            const YAML::Node l = v["track_loss"];
            o << "| " << m << " | " << r["name"].as<std::string>() << " | "
              << NumberOrDash(by_ate[k].first, "%.3g") << " | " << v["lost_frames"].Scalar()
              << " | ";
            if (l && l.IsMap()) {
                o << l["zone"].Scalar() << NumberOrDash(ReportNumber(l["distance_m"]), " at %.0f m")
                  << ", " << l["cause"].Scalar() << ", said " << l["status"].Scalar();
            } else {
                o << "kept track";
            }
            o << " |\n";
        }
    }
    o << "\n";
}

}  // namespace spanbench::loop
