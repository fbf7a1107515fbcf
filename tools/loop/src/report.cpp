// report.json (schema spanbench.report/1, docs/design.md): a run's entry, the report around the
// entries, and the files written beside it (sweep.csv, summary.csv, sweep_ate.png).
#include "spanbench/loop/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/json.hpp"
#include "spanbench/plot/series_plot.hpp"

namespace spanbench::loop {
namespace {

using Timing = FrameTiming;

// null statistics where the category has no frame (a mean over none is no figure).
void Stats(JsonWriter& j, const char* key, const sim::ErrorStats& s) {
    j.Key(key).BeginObject();
    if (s.count > 0) {
        j.Key("mean").Number(s.mean).Key("rmse").Number(s.rmse).Key("max").Number(s.max);
    } else {
        j.Key("mean").Null().Key("rmse").Null().Key("max").Null();
    }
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

void ScoreFields(JsonWriter& j, const sim::Score& s) {
    Zones(j, "ate_m", s.ate_all, s.ate_tower, s.ate_span);
    Zones(j, "are_deg", s.are_all, s.are_tower, s.are_span);
    Stats(j, "along_span_m", s.along_span);
    j.Key("decomposition_m").BeginObject();
    Zones(j, "along", s.along[0], s.along[1], s.along[2]);
    Zones(j, "lateral", s.lateral[0], s.lateral[1], s.lateral[2]);
    Zones(j, "vertical", s.vertical[0], s.vertical[1], s.vertical[2]);
    j.EndObject();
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

std::string RunEntryJson(const RunResult& run) {
    JsonWriter j(2);  // inside the report's object and its `runs` array
    j.BeginObject().Key("name").String(run.point.name).Key("point").Integer(run.point.index);
    j.Key("grid").BeginObject();
    for (const GridValue& v : run.point.grid) {
        j.Key(v.key);
        v.number ? j.Raw(v.text) : j.String(v.text);
    }
    j.EndObject();
    j.Key("speed_kmh").Number(run.speed_kmh);
    j.Key("missing_fraction").Number(run.missing_fraction);
    j.Key("world_dir").String(run.world_dir).Key("map_dir").String(run.map_dir);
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
        double total_ms = 0.0;
        for (double ms : m.frame_ms) total_ms += ms;
        j.Key("total").Number(total_ms).EndObject();
        j.Key("lost_frames").Integer(m.lost_frames);
        j.Key("degraded_frames").Integer(m.degraded_frames);
        j.Key("confidently_wrong_frames").Integer(m.confidently_wrong_frames);
        WriteIntegrity(j, m.integrity);
        if (m.nees >= 0) {
            j.Key("nees").Number(m.nees);
        } else {
            j.Key("nees").Null();
        }
        WriteTrackLoss(j, m.track_loss);
        // The method's rms in the span over the bound's, along (bound_ratio), lateral and
        // vertical (1 = at the bound), over the same scored span frames.
        const std::pair<const char*, std::pair<double, const sim::ErrorStats*>> ratios[] = {
            {"bound_ratio", {run.bound.along_rms_m, &m.score.along[2]}},
            {"bound_ratio_lateral", {run.bound.lateral_rms_m, &m.score.lateral[2]}},
            {"bound_ratio_vertical", {run.bound.vertical_rms_m, &m.score.vertical[2]}}};
        for (const auto& [key, v] : ratios) {
            if (v.first > 0 && v.second->count > 0) {
                j.Key(key).Number(v.second->rmse / v.first);
            } else {
                j.Key(key).Null();
            }
        }
        j.EndObject();
    }
    j.EndObject().EndObject();
    std::string out = j.str();
    out.pop_back();  // an element to embed
    return out;
}

ReportRun ParseRunEntry(const std::string& json, const std::string& source) {
    ReportRun r;
    r.json = json;
    try {
        r.parsed = YAML::Load(json);
        r.name = r.parsed["name"].as<std::string>();
        r.point = r.parsed["point"].as<int>();
    } catch (const YAML::Exception& e) {
        throw InputError(source + ": not a run entry of a spanbench.report/1 (" + e.what() + ")");
    }
    return r;
}

namespace {

void MapFields(JsonWriter& j, const MapSummary& m) {
    j.Key("wires").Integer(m.wires).Key("bytes_per_wire_max").Integer(m.bytes_per_wire_max);
    j.Key("raw_wire_cloud_bytes").Integer(m.raw_wire_cloud_bytes);
    j.Key("separation_precision").Number(m.separation_precision);
    j.Key("separation_recall").Number(m.separation_recall);
}

// A summary tree: objects as they are, numbers (%.17g text) as numbers, null as null.
void Tree(JsonWriter& j, const YAML::Node& n) {
    if (n.IsMap()) {
        j.BeginObject();
        for (const auto& kv : n) {
            j.Key(kv.first.Scalar());
            Tree(j, kv.second);
        }
        j.EndObject();
    } else if (n.IsScalar()) {
        j.Number(std::strtod(n.Scalar().c_str(), nullptr));
    } else {
        j.Null();
    }
}

void Summary(JsonWriter& j, const std::vector<SummaryPoint>& summary) {
    j.Break().Key("summary").BeginArray();
    for (const SummaryPoint& p : summary) {
        j.Break().BeginObject().Key("name").String(p.name).Key("grid").BeginObject();
        for (const GridValue& v : p.grid) {
            j.Key(v.key);
            v.number ? j.Raw(v.text) : j.String(v.text);
        }
        j.EndObject().Key("seeds").BeginArray();
        for (const std::string& s : p.seeds) j.Raw(s);
        j.EndArray().Key("runs").BeginArray();
        for (const std::string& r : p.runs) j.String(r);
        j.EndArray();
        j.Break().Key("mean");
        Tree(j, p.mean);
        j.Break().Key("ci95");
        Tree(j, p.ci95);
        j.Break().Key("anees").BeginObject();
        for (const auto& [method, t] : p.anees) {
            j.Key(method).BeginObject().Key("per_dof").Number(t.per_dof).Key("lo").Number(t.lo);
            j.Key("hi").Number(t.hi).Key("runs").Integer(t.runs);
            j.Key("verdict").String(t.verdict()).EndObject();
        }
        j.EndObject().EndObject();
    }
    j.EndArray();
}

}  // namespace

std::vector<ReportMap> MapsByFirstUse(const ReportDoc& doc) {
    std::vector<ReportMap> out;
    for (const ReportRun& r : doc.runs) {
        const std::string dir = r.parsed["map_dir"].as<std::string>();
        bool seen = false;
        for (const ReportMap& m : out) seen = seen || m.dir == dir;
        if (seen) continue;
        bool found = false;
        for (const ReportMap& m : doc.maps) {
            if (m.dir == dir && !found) out.push_back(m), found = true;
        }
        if (!found) throw InputError("report: run '" + r.name + "' has a map without stats");
    }
    return out;
}

std::string ReportJson(const ReportDoc& doc) {
    JsonWriter j;
    j.BeginObject().Key("schema").String("spanbench.report/1").Key("name").String(doc.name);
    if (doc.partial) {
        const ShardInfo& s = *doc.partial;
        j.Break().Key("partial").BeginObject();
        j.Key("shard").String(std::to_string(s.index) + "/" + std::to_string(s.count));
        j.Key("index").Integer(s.index).Key("count").Integer(s.count);
        j.Key("points").Integer(s.points).Key("config_hash").String(s.config_hash);
        j.Key("firings").Integer(doc.sim.firings).Key("raycast_s").Number(doc.sim.raycast_s, 17);
        j.Key("sensor_firings_per_s").Number(doc.sim.sensor_firings_per_s, 17);
        j.Key("names").BeginArray();
        for (const std::string& n : s.names) j.String(n);
        j.EndArray().EndObject();
    }
    const SimSummary& sim = doc.sim;
    j.Break().Key("sim").BeginObject();
    j.Key("frames").Integer(sim.frames).Key("rays").Integer(sim.rays);
    j.Key("rays_per_s").Number(sim.raycast_s > 0 ? sim.rays / sim.raycast_s : 0.0);
    j.Key("realtime_factor").Number(sim.realtime_factor()).EndObject();
    // Maps in order of first use; `map` is the first run's (the one-map reports' key).
    const std::vector<ReportMap> maps = MapsByFirstUse(doc);
    if (!maps.empty()) {
        j.Break().Key("map").BeginObject();
        MapFields(j, maps.front().stats);
        j.EndObject();
    }
    j.Break().Key("maps").BeginArray();
    for (const ReportMap& m : maps) {
        j.BeginObject().Key("dir").String(m.dir);
        MapFields(j, m.stats);
        j.EndObject();
    }
    j.EndArray();
    j.Break().Key("runs").BeginArray();
    for (const ReportRun& r : doc.runs) j.Break().Raw(r.json);
    j.EndArray();
    if (!doc.partial) {
        const std::vector<SummaryPoint> summary = Summarize(doc.runs);
        if (!summary.empty()) Summary(j, summary);
    }
    if (doc.paper) {
        j.Break().Key("paper");
        PaperJson(j, *doc.paper);
    }
    j.EndObject();
    return j.str();
}

namespace {

double Value(const YAML::Node& n) {
    return n && n.IsScalar() ? std::strtod(n.Scalar().c_str(), nullptr) : std::nan("");
}

// sweep.csv (a row per run: speed, missing fraction, each method's mean ATE and ARE) or, with
// seeds, summary.csv (a row per grid point: the means and their ci95), and the plot against
// whichever of speed or missing fraction the rows vary.
void WriteSweep(const ReportDoc& doc, const std::string& out) {
    const std::vector<SummaryPoint> summary = Summarize(doc.runs);
    std::vector<std::string> methods;
    for (const auto& kv : doc.runs.front().parsed["methods"]) methods.push_back(kv.first.Scalar());
    auto write = [&](const std::string& file, const std::vector<YAML::Node>& rows,
                     const std::vector<YAML::Node>& cis) {
        std::ostringstream csv;
        csv << "speed_kmh,missing_fraction";  // numbers only: rows in grid order
        for (const std::string& m : methods) {
            csv << "," << m << "_ate_m," << m << "_are_deg";
            if (!cis.empty()) csv << "," << m << "_ate_m_ci95," << m << "_are_deg_ci95";
        }
        csv << "\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            csv << Value(rows[i]["speed_kmh"]) << "," << Value(rows[i]["missing_fraction"]);
            for (const std::string& m : methods) {
                const YAML::Node r = rows[i]["methods"][m];
                csv << "," << Value(r["ate_m"]["all"]["mean"]) << ","
                    << Value(r["are_deg"]["all"]["mean"]);
                if (cis.empty()) continue;
                const YAML::Node c = cis[i]["methods"][m];
                csv << "," << Value(c["ate_m"]["all"]["mean"]) << ","
                    << Value(c["are_deg"]["all"]["mean"]);
            }
            csv << "\n";
        }
        io::WriteTextAtomically(out + "/" + file, csv.str());
    };
    std::vector<YAML::Node> rows, cis;
    for (const SummaryPoint& p : summary) rows.push_back(p.mean), cis.push_back(p.ci95);
    if (!summary.empty()) write("summary.csv", rows, cis);
    rows.clear();
    for (const ReportRun& r : doc.runs) rows.push_back(r.parsed);
    write("sweep.csv", rows, {});
    bool speeds_vary = false;
    for (const ReportRun& r : doc.runs) {
        speeds_vary = speeds_vary ||
                      Value(r.parsed["speed_kmh"]) != Value(doc.runs.front().parsed["speed_kmh"]);
    }
    std::vector<std::string> ys;
    for (const std::string& m : methods) ys.push_back(m + "_ate_m");
    plot::SeriesOptions options;
    options.y_label = summary.empty() ? "ATE mean [m]" : "ATE mean over seeds [m]";
    plot::SeriesPlot(out + (summary.empty() ? "/sweep.csv" : "/summary.csv"),
                     speeds_vary ? "speed_kmh" : "missing_fraction", ys, out + "/sweep_ate.png",
                     options);
}

// A grid of two numeric keys: per method, span ATE against the second key, a curve per value
// of the first (heatmap_<method>.csv/.png); methods with a cell without span frames are left out.
void WriteHeatmapPlots(const ReportDoc& doc, const std::string& out,
                       std::vector<std::string>* figures) {
    std::vector<YAML::Node> runs;
    for (const ReportRun& r : doc.runs) runs.push_back(r.parsed);
    const std::optional<Heatmap> h = HeatmapOf(runs);
    if (!h) return;
    for (const std::string& m : h->methods) {
        const auto& cells = h->cells.at(m);
        bool positive = true;
        for (const auto& row : cells) {
            for (const Heatmap::Cell& c : row) positive = positive && c.span_ate_m > 0;
        }
        if (!positive) continue;
        std::ostringstream csv;
        std::vector<std::string> ys;
        csv << h->col_key;
        for (const std::string& r : h->rows) {
            ys.push_back(h->row_key + "=" + r);
            csv << "," << ys.back();
        }
        csv << "\n";
        for (std::size_t c = 0; c < h->cols.size(); ++c) {
            csv << h->cols[c];
            for (std::size_t r = 0; r < h->rows.size(); ++r) csv << "," << cells[r][c].span_ate_m;
            csv << "\n";
        }
        const std::string stem = "heatmap_" + m;
        io::WriteTextAtomically(out + "/" + stem + ".csv", csv.str());
        plot::SeriesOptions options;
        options.title = m;
        options.y_label = "span ATE mean [m]";
        options.log_y = true;
        plot::SeriesPlot(out + "/" + stem + ".csv", h->col_key, ys, out + "/" + stem + ".png",
                         options);
        figures->push_back(stem + ".png");
    }
}

}  // namespace

void WriteReport(const ReportDoc& doc, const std::string& out) {
    namespace fs = std::filesystem;
    std::vector<std::string> figures;
    if (doc.runs.size() > 1 && !doc.partial) {
        WriteSweep(doc, out);
        figures.push_back("sweep_ate.png");
        WriteHeatmapPlots(doc, out, &figures);
    }
    for (const ReportRun& r : doc.runs) {
        for (const char* f : {"/errors.png", "/snapshot.png"}) {
            if (fs::exists(out + "/" + r.name + f)) figures.push_back(r.name + f);
        }
    }
    io::WriteTextAtomically(out + "/report.json", ReportJson(doc));
    io::WriteTextAtomically(out + "/report.md", ReportMarkdown(doc, figures));
}

}  // namespace spanbench::loop
