// report.md from the report's run entries: a table per run, the areas in flight order, the
// summary over seeds (mean ± ci95), then the figures.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "report_distribution.hpp"
#include "report_text.hpp"
#include "spanbench/loop/report.hpp"

namespace spanbench::loop {
namespace {

std::string Fmt(const char* format, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), format, a, b, c);
    return buf;
}

// " | x" per number, "-" where the report has null (a category without frames).
std::string Cells(const std::vector<YAML::Node>& numbers) {
    std::string out;
    for (const YAML::Node& n : numbers) out += " | " + NumberOrDash(ReportNumber(n), "%.3f");
    return out;
}

// Hazardously misleading frames, misleading-information rate and availability, horizontal /
// vertical (loop/integrity.hpp); "-" for a report written before protection levels.
std::string Integrity(const YAML::Node& g) {
    if (!g || !g.IsMap()) return "- | - | -";
    const YAML::Node &h = g["horizontal"], &v = g["vertical"];
    return h["hazardous"].Scalar() + " / " + v["hazardous"].Scalar() +
           Fmt(" | %.3f / %.3f", ReportNumber(h["misleading_rate"]),
               ReportNumber(v["misleading_rate"])) +
           Fmt(" | %.2f / %.2f", ReportNumber(h["availability"]), ReportNumber(v["availability"]));
}

void RunTables(std::ostringstream& o, const YAML::Node& run) {
    const YAML::Node& b = run["bound"];
    o << "## " << run["name"].as<std::string>()
      << Fmt(" (%.0f km/h)\n\n", ReportNumber(run["speed_kmh"]));
    o << Fmt("Bound (approximate: posterior Cramér–Rao bound of a 15-state IMU + returns "
             "filter along the true trajectory under the simulator's noise model, "
             "loop/bound.hpp; scored span frames, rms): along-span %.3f m, lateral %.3f m, ",
             ReportNumber(b["along_rms_m"]), ReportNumber(b["lateral_rms_m"]))
      << Fmt("vertical %.3f m. One run's ratio to it is one noise draw: read it over seeds.\n\n",
             ReportNumber(b["vertical_rms_m"]));
    o << "| method | ATE mean [m] | ATE tower | ATE span | along-span [m] | ARE mean [deg] | "
         "ARE tower | ARE span | ATE at cruise | drift [%] | drift [deg/100 m] | "
         "frame ms mean / p95 | lost | degraded | HMI h / v | MI h / v | available h / v | "
         "span rms / bound along, lateral, vertical |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& kv : run["methods"]) {
        const YAML::Node& m = kv.second;
        const YAML::Node &ate = m["ate_m"], &are = m["are_deg"];
        o << "| " << kv.first.Scalar()
          << Cells({ate["all"]["mean"], ate["tower"]["mean"], ate["span"]["mean"],
                    m["along_span_m"]["mean"], are["all"]["mean"], are["tower"]["mean"],
                    are["span"]["mean"], m["cruise"]["ate_m"]["mean"]})
          << Fmt(" | %.2f | %.3f", ReportNumber(m["trans_err_pct"]),
                 ReportNumber(m["rot_err_deg_per_100m"]))
          << Fmt(" | %.1f / %.1f", ReportNumber(m["frame_ms"]["mean"]),
                 ReportNumber(m["frame_ms"]["p95"]))
          << " | " << m["lost_frames"].Scalar() << " | " << m["degraded_frames"].Scalar() << " | "
          << Integrity(m["integrity"]) << " | "
          << NumberOrDash(ReportNumber(m["bound_ratio"]), "%.1f") << ", "
          << NumberOrDash(ReportNumber(m["bound_ratio_lateral"]), "%.1f") << ", "
          << NumberOrDash(ReportNumber(m["bound_ratio_vertical"]), "%.1f") << " |\n";
    }
    o << "\n";
    o << "Error decomposition, rms [m] along the span / across it / vertical:\n\n"
         "| method | all | tower | span |\n|---|---|---|---|\n";
    for (const auto& kv : run["methods"]) {
        const YAML::Node& d = kv.second["decomposition_m"];
        o << "| " << kv.first.Scalar();
        for (const char* zone : {"all", "tower", "span"}) {
            o << " | " << NumberOrDash(ReportNumber(d["along"][zone]["rmse"]), "%.3f") << " / "
              << NumberOrDash(ReportNumber(d["lateral"][zone]["rmse"]), "%.3f") << " / "
              << NumberOrDash(ReportNumber(d["vertical"][zone]["rmse"]), "%.3f");
        }
        o << " |\n";
    }
    o << "\n";
    // Where each method first lost track (loop/track_loss.hpp), from its own status and
    // covariance; methods that kept it are left out.
    bool any_loss = false;
    for (const auto& kv : run["methods"]) any_loss = any_loss || kv.second["track_loss"].IsMap();
    if (any_loss) {
        o << "Where a method first lost track (its error beyond an alert limit for 5 s on), and "
             "why:\n\n| method | frame | t [s] | zone | travelled [m] | said | error / sigma | "
             "cause |\n|---|---|---|---|---|---|---|---|\n";
        for (const auto& kv : run["methods"]) {
            const YAML::Node& l = kv.second["track_loss"];
            if (!l.IsMap()) continue;
            o << "| " << kv.first.Scalar() << " | " << l["frame"].Scalar()
              << Fmt(" | %.1f | ", ReportNumber(l["t"])) << l["zone"].Scalar()
              << Fmt(" | %.0f | ", ReportNumber(l["distance_m"])) << l["status"].Scalar() << " | "
              << NumberOrDash(ReportNumber(l["sigma_ratio"]), "%.1f") << " | "
              << l["cause"].Scalar() << " |\n";
        }
        o << "\n";
    }
    // The paper's Tables 2–3: ATE / ARE mean per area in flight order.
    const YAML::Node& areas = run["methods"].begin()->second["areas"];
    if (areas.size() == 0) return;
    o << "ATE / ARE mean per area (the zones in flight order):\n\n| method |";
    for (const auto& a : areas) {
        o << " " << a.first.Scalar() << " (" << a.second["zone"].Scalar() << ") |";
    }
    o << "\n|---|";
    for (std::size_t i = 0; i < areas.size(); ++i) o << "---|";
    o << "\n";
    for (const auto& kv : run["methods"]) {
        o << "| " << kv.first.Scalar() << " |";
        for (const auto& a : kv.second["areas"]) {
            o << Fmt(" %.2f m / %.2f deg |", ReportNumber(a.second["ate_m"]["mean"]),
                     ReportNumber(a.second["are_deg"]["mean"]));
        }
        o << "\n";
    }
    o << "\n";
}

std::string PlusMinus(const YAML::Node& mean, const YAML::Node& ci) {
    const double m = ReportNumber(mean), c = ReportNumber(ci);
    if (!std::isfinite(m)) return "-";
    return std::isfinite(c) ? Fmt("%.3g ± %.2g", m, c) : Fmt("%.3g", m);
}

// "2.1 [0.56, 1.57] over-confident", or "-" without a NEES in every run.
std::string Anees(const SummaryPoint& p, const std::string& method) {
    for (const auto& [name, t] : p.anees) {
        if (name == method) return Fmt("%.3g [%.2f, %.2f] ", t.per_dof, t.lo, t.hi) + t.verdict();
    }
    return "-";
}

void SummaryTable(std::ostringstream& o, const std::vector<SummaryPoint>& summary) {
    o << "## Over seeds: mean ± 95 % interval (Student t)\n\n";
    o << "| grid point | seeds | method | ATE mean [m] | ATE span | ATE at cruise | ARE mean "
         "[deg] | along-span rms [m] | bound along [m] | rms / bound along | lateral | "
         "vertical | lost | "
         "HMI h | HMI v | MI rate h | ANEES per dof [95 % interval] |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SummaryPoint& p : summary) {
        for (const auto& kv : p.mean["methods"]) {
            const std::string method = kv.first.Scalar();
            const YAML::Node &m = kv.second, &c = p.ci95["methods"][method];
            o << "| " << p.name << " | " << p.seeds.size() << " | " << method << " | "
              << PlusMinus(m["ate_m"]["all"]["mean"], c["ate_m"]["all"]["mean"]) << " | "
              << PlusMinus(m["ate_m"]["span"]["mean"], c["ate_m"]["span"]["mean"]) << " | "
              << PlusMinus(m["cruise"]["ate_m"]["mean"], c["cruise"]["ate_m"]["mean"]) << " | "
              << PlusMinus(m["are_deg"]["all"]["mean"], c["are_deg"]["all"]["mean"]) << " | "
              << PlusMinus(m["along_span_m"]["rmse"], c["along_span_m"]["rmse"]) << " | "
              << PlusMinus(p.mean["bound"]["along_rms_m"], p.ci95["bound"]["along_rms_m"]) << " | "
              << PlusMinus(m["bound_ratio"], c["bound_ratio"]) << " | "
              << PlusMinus(m["bound_ratio_lateral"], c["bound_ratio_lateral"]) << " | "
              << PlusMinus(m["bound_ratio_vertical"], c["bound_ratio_vertical"]) << " | "
              << PlusMinus(m["lost_frames"], c["lost_frames"]) << " | "
              << PlusMinus(m["integrity"]["horizontal"]["hazardous"],
                           c["integrity"]["horizontal"]["hazardous"])
              << " | "
              << PlusMinus(m["integrity"]["vertical"]["hazardous"],
                           c["integrity"]["vertical"]["hazardous"])
              << " | "
              << PlusMinus(m["integrity"]["horizontal"]["misleading_rate"],
                           c["integrity"]["horizontal"]["misleading_rate"])
              << " | " << Anees(p, method) << " |\n";
        }
    }
    o << "\n";
}

}  // namespace

std::string ReportMarkdown(const ReportDoc& doc, const std::vector<std::string>& figures) {
    std::ostringstream o;
    o << "# spanbench report: " << doc.name << "\n\n";
    if (doc.partial) {
        o << "Partial report: shard " << doc.partial->index << " of " << doc.partial->count << ", "
          << doc.runs.size() << " of " << doc.partial->points
          << " grid points (`spanbench merge` the shards for the whole report).\n\n";
    }
    const SimSummary& s = doc.sim;
    o << "Simulation: " << s.frames << " frames, "
      << Fmt("%.3g rays/s, %.1fx real time", s.raycast_s > 0 ? s.rays / s.raycast_s : 0,
             s.realtime_factor())
      << ".";
    for (const ReportMap& m : MapsByFirstUse(doc)) {
        o << "  Map `" << m.dir << "`: " << m.stats.wires << " wires, at most "
          << m.stats.bytes_per_wire_max << " B each, against " << m.stats.raw_wire_cloud_bytes
          << " B of raw wire points"
          << Fmt(" (wire/tower separation precision %.3f, recall %.3f).",
                 m.stats.separation_precision, m.stats.separation_recall);
    }
    o << "\n\n";
    if (!doc.partial) {
        std::vector<YAML::Node> runs;
        for (const ReportRun& r : doc.runs) runs.push_back(r.parsed);
        if (doc.paper) PaperMarkdown(o, *doc.paper, runs);
        GridHeatmaps(o, runs);
        std::vector<double> recall;
        for (const ReportMap& m : doc.maps) recall.push_back(m.stats.separation_recall);
        DistributionTable(o, runs, recall);
        const std::vector<SummaryPoint> summary = Summarize(doc.runs);
        if (!summary.empty()) SummaryTable(o, summary);
    }
    for (const ReportRun& r : doc.runs) RunTables(o, r.parsed);
    for (const std::string& f : figures) o << "![" << f << "](" << f << ")\n\n";
    o << "Errors as evo_ape computes them (no alignment; rotation error = angle of R_estᵀR_gt); "
         "drift as the KITTI devkit; tower zones within the world's tower_zone_radius_m.\n";
    return o.str();
}

}  // namespace spanbench::loop
