// report.json (DESIGN.md schema spanbench.report/1) and report.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/json.hpp"

namespace spanbench::loop {
namespace {

using Timing = FrameTiming;

std::string Fmt(const char* format, double a, double b = 0, double c = 0) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), format, a, b, c);
    return buf;
}

}  // namespace

namespace {

void Stats(JsonWriter& j, const char* key, const sim::ErrorStats& s) {
    j.Key(key).BeginObject();
    j.Key("mean").Number(s.mean).Key("rmse").Number(s.rmse).Key("max").Number(s.max);
    j.EndObject();
}

// One object per error kind, with its all / tower / span statistics.
void Zones(JsonWriter& j, const char* key, const sim::ErrorStats& all, const sim::ErrorStats& tower,
           const sim::ErrorStats& span) {
    j.Key(key).BeginObject();
    Stats(j, "all", all);
    Stats(j, "tower", tower);
    Stats(j, "span", span);
    j.EndObject();
}

std::string ZoneName(const worlds::Zone& z) {
    return (z.kind == worlds::Zone::Kind::kTower ? "T" : "S") + std::to_string(z.index);
}

void ScoreFields(JsonWriter& j, const sim::Score& s) {
    Zones(j, "ate_m", s.ate_all, s.ate_tower, s.ate_span);
    Zones(j, "are_deg", s.are_all, s.are_tower, s.are_span);
    Stats(j, "along_span_m", s.along_span);
    j.Key("areas").BeginObject();
    for (const sim::AreaScore& a : s.areas) {
        j.Key(a.name).BeginObject().Key("zone").String(ZoneName(a.zone));
        j.Key("frames").Integer(a.ate.count);
        Stats(j, "ate_m", a.ate);
        Stats(j, "are_deg", a.are);
        j.EndObject();
    }
    j.EndObject();
    j.Key("cruise").BeginObject().Key("frames").Integer(s.ate_cruise.count);
    Stats(j, "ate_m", s.ate_cruise);
    Stats(j, "are_deg", s.are_cruise);
    j.EndObject();
    j.Key("trans_err_pct").Number(s.trans_err_pct);
    j.Key("rot_err_deg_per_100m").Number(s.rot_err_deg_per_100m);
    j.Key("frames").Integer(static_cast<std::int64_t>(s.frames.size()));
    j.Key("unmatched").Integer(s.unmatched);
}

}  // namespace

std::string ScoreJson(const sim::Score& score) {
    JsonWriter j;
    j.BeginObject();
    ScoreFields(j, score);
    j.EndObject();
    std::string out = j.str();
    out.pop_back();  // no trailing newline: an object to embed
    return out;
}

std::string ReportJson(const ExperimentResult& r) {
    JsonWriter j;
    j.BeginObject().Key("schema").String("spanbench.report/1").Key("name").String(r.name);
    j.Break().Key("sim").BeginObject();
    j.Key("frames").Integer(r.sim.frames).Key("rays").Integer(r.sim.rays);
    j.Key("rays_per_s").Number(r.sim.raycast_s > 0 ? r.sim.rays / r.sim.raycast_s : 0.0);
    j.Key("realtime_factor").Number(r.sim.realtime_factor).EndObject();
    j.Break().Key("map").BeginObject();
    j.Key("wires").Integer(r.map.wires).Key("bytes_per_wire_max").Integer(r.map.bytes_per_wire_max);
    j.Key("raw_wire_cloud_bytes").Integer(r.map.raw_wire_cloud_bytes);
    j.Key("separation_precision").Number(r.map.separation_precision);
    j.Key("separation_recall").Number(r.map.separation_recall).EndObject();
    j.Break().Key("runs").BeginArray();
    for (const RunResult& run : r.runs) {
        j.Break().BeginObject().Key("name").String(run.spec.name);
        j.Key("speed_kmh").Number(run.speed_kmh);
        j.Key("missing_fraction").Number(run.missing_fraction);
        j.Key("bound").BeginObject().Key("along_rms_m").Number(run.bound.along_rms_m);
        j.Key("lateral_rms_m").Number(run.bound.lateral_rms_m);
        j.Key("vertical_rms_m").Number(run.bound.vertical_rms_m);
        j.Key("span_frames").Integer(run.bound.span_frames).EndObject();
        j.Key("methods").BeginObject();
        for (const MethodResult& m : run.methods) {
            const Timing t = TimingOf(m.frame_ms);
            j.Break().Key(m.name).BeginObject();
            ScoreFields(j, m.score);
            j.Key("frame_ms").BeginObject();
            j.Key("mean").Number(t.mean).Key("p95").Number(t.p95).Key("max").Number(t.max);
            j.EndObject();
            j.Key("lost_frames").Integer(m.lost_frames);
            j.Key("degraded_frames").Integer(m.degraded_frames);
            j.Key("confidently_wrong_frames").Integer(m.confidently_wrong_frames);
            if (m.nees >= 0) {
                j.Key("nees").Number(m.nees);
            } else {
                j.Key("nees").Null();
            }
            // The method's along-span rms in the span over the bound's (1 = at the limit).
            if (run.bound.along_rms_m > 0 && m.score.along_span.count > 0) {
                j.Key("bound_ratio").Number(m.score.along_span.rmse / run.bound.along_rms_m);
            } else {
                j.Key("bound_ratio").Null();
            }
            j.EndObject();
        }
        j.EndObject().EndObject();
    }
    j.EndArray().EndObject();
    return j.str();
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
        o << Fmt("Physical limit (posterior Cramér–Rao bound of a 15-state IMU + returns filter "
                 "along the true trajectory, span frames, rms): along-span %.3f m, lateral %.3f "
                 "m, ",
                 run.bound.along_rms_m, run.bound.lateral_rms_m)
          << Fmt("vertical %.3f m.\n\n", run.bound.vertical_rms_m);
        o << "| method | ATE mean [m] | ATE tower | ATE span | along-span [m] | ARE mean [deg] | "
             "ARE tower | ARE span | ATE at cruise | drift [%] | drift [deg/100 m] | "
             "frame ms mean / p95 | lost | confidently wrong | along-span rms / bound |\n";
        o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const MethodResult& m : run.methods) {
            const sim::Score& s = m.score;
            const Timing t = TimingOf(m.frame_ms);
            o << "| " << m.name << Fmt(" | %.3f | %.3f", s.ate_all.mean, s.ate_tower.mean)
              << Fmt(" | %.3f | %.3f", s.ate_span.mean, s.along_span.mean)
              << Fmt(" | %.3f | %.3f | %.3f", s.are_all.mean, s.are_tower.mean, s.are_span.mean)
              << Fmt(" | %.3f", s.ate_cruise.mean)
              << Fmt(" | %.2f | %.3f", s.trans_err_pct, s.rot_err_deg_per_100m)
              << Fmt(" | %.1f / %.1f", t.mean, t.p95) << " | " << m.lost_frames << " | "
              << m.confidently_wrong_frames << " | "
              << (run.bound.along_rms_m > 0
                      ? Fmt("%.1f", m.score.along_span.rmse / run.bound.along_rms_m)
                      : std::string("-"))
              << " |\n";
        }
        o << "\n";
        // The paper's Tables 2–3: ATE / ARE mean per area in flight order.
        const std::vector<sim::AreaScore>& areas = run.methods.front().score.areas;
        if (!areas.empty()) {
            o << "ATE / ARE mean per area (the zones in flight order):\n\n| method |";
            for (const sim::AreaScore& a : areas)
                o << " " << a.name << " (" << ZoneName(a.zone) << ") |";
            o << "\n|---|";
            for (std::size_t i = 0; i < areas.size(); ++i) o << "---|";
            o << "\n";
            for (const MethodResult& m : run.methods) {
                o << "| " << m.name << " |";
                for (const sim::AreaScore& a : m.score.areas) {
                    o << Fmt(" %.2f m / %.2f deg |", a.ate.mean, a.are.mean);
                }
                o << "\n";
            }
            o << "\n";
        }
    }
    for (const std::string& f : figures) o << "![" << f << "](" << f << ")\n\n";
    o << "Errors as evo_ape computes them (no alignment; rotation error = angle of R_estᵀR_gt); "
         "drift as the KITTI devkit; tower zones within the world's tower_zone_radius_m.\n";
    return o.str();
}

}  // namespace spanbench::loop
