// report.json (DESIGN.md schema spanbench.report/1) and report.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiment.hpp"

namespace spanbench::cli {
namespace {

struct Timing {
    double mean = 0.0, p95 = 0.0, max = 0.0;
};

Timing TimingOf(std::vector<double> ms) {
    Timing t;
    if (ms.empty()) return t;
    for (double x : ms) t.mean += x;
    t.mean /= ms.size();
    std::sort(ms.begin(), ms.end());
    // Nearest-rank percentile: the smallest value with at least 95 % of the frames at or below.
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * ms.size()));
    t.p95 = ms[std::max<std::size_t>(rank, 1) - 1];
    t.max = ms.back();
    return t;
}

std::string Fmt(const char* format, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), format, a, b, c);
    return buf;
}

}  // namespace

std::string ReportJson(const ExperimentResult& r) {
    std::ostringstream o;
    o << "{\"schema\": \"spanbench.report/1\", \"name\": \"" << r.name << "\",\n";
    o << " \"sim\": {\"frames\": " << r.sim.frames << ", \"rays\": " << r.sim.rays
      << Fmt(", \"rays_per_s\": %.6g, \"realtime_factor\": %.6g},\n",
             r.sim.raycast_s > 0 ? r.sim.rays / r.sim.raycast_s : 0.0, r.sim.realtime_factor);
    o << " \"map\": {\"wires\": " << r.map.wires
      << ", \"bytes_per_wire_max\": " << r.map.bytes_per_wire_max
      << ", \"raw_wire_cloud_bytes\": " << r.map.raw_wire_cloud_bytes
      << Fmt(", \"separation_precision\": %.6g, \"separation_recall\": %.6g},\n",
             r.map.separation_precision, r.map.separation_recall);
    o << " \"runs\": [";
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
        const RunResult& run = r.runs[i];
        o << (i ? ",\n  " : "\n  ") << "{\"name\": \"" << run.spec.name << "\""
          << Fmt(", \"speed_kmh\": %.6g", run.speed_kmh) << ", \"methods\": {";
        for (std::size_t m = 0; m < run.methods.size(); ++m) {
            const MethodResult& mr = run.methods[m];
            const Timing t = TimingOf(mr.frame_ms);
            const std::string extra =
                Fmt("\"frame_ms\": {\"mean\": %.6g, \"p95\": %.6g, \"max\": %.6g}", t.mean, t.p95,
                    t.max) +
                ", \"lost_frames\": " + std::to_string(mr.lost_frames) +
                ", \"degraded_frames\": " + std::to_string(mr.degraded_frames);
            o << (m ? ",\n    " : "\n    ") << "\"" << mr.name
              << "\": " << sim::ScoreJson(mr.score, extra);
        }
        o << "}}";
    }
    o << "]}\n";
    return o.str();
}

std::string ReportMarkdown(const ExperimentResult& r, const std::vector<std::string>& figures) {
    std::ostringstream o;
    o << "# spanbench report: " << r.name << "\n\n";
    o << "Simulation: " << r.sim.frames << " frames, "
      << Fmt("%.3g rays/s, %.1fx real time", r.sim.raycast_s > 0 ? r.sim.rays / r.sim.raycast_s : 0,
             r.sim.realtime_factor)
      << ".  Map: " << r.map.wires << " wires, at most " << r.map.bytes_per_wire_max
      << " B each, against " << r.map.raw_wire_cloud_bytes << " B of raw wire points"
      << Fmt(" (wire/tower separation precision %.3f, recall %.3f).\n\n",
             r.map.separation_precision, r.map.separation_recall);
    for (const RunResult& run : r.runs) {
        o << "## " << run.spec.name << Fmt(" (%.0f km/h)\n\n", run.speed_kmh);
        o << "| method | ATE mean [m] | ATE tower | ATE span | along-span [m] | ARE mean [deg] | "
             "ARE tower | ARE span | drift [%] | drift [deg/100 m] | frame ms mean / p95 | "
             "lost |\n";
        o << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const MethodResult& m : run.methods) {
            const sim::Score& s = m.score;
            const Timing t = TimingOf(m.frame_ms);
            o << "| " << m.name << Fmt(" | %.3f | %.3f", s.ate_all.mean, s.ate_tower.mean)
              << Fmt(" | %.3f | %.3f", s.ate_span.mean, s.along_span.mean)
              << Fmt(" | %.3f | %.3f | %.3f", s.are_all.mean, s.are_tower.mean, s.are_span.mean)
              << Fmt(" | %.2f | %.3f", s.trans_err_pct, s.rot_err_deg_per_100m)
              << Fmt(" | %.1f / %.1f", t.mean, t.p95) << " | " << m.lost_frames << " |\n";
        }
        o << "\n";
    }
    for (const std::string& f : figures) o << "![" << f << "](" << f << ")\n\n";
    o << "Errors as evo_ape computes them (no alignment; rotation error = angle of R_estᵀR_gt); "
         "drift as the KITTI devkit; tower zones within the world's tower_zone_radius_m.\n";
    return o.str();
}

}  // namespace spanbench::cli
