// spanbench merge: shards' partial reports into the report of the whole grid.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/report.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError(p.string() + ": cannot read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

YAML::Node LoadReport(const std::string& dir) {
    const fs::path path = fs::path(dir) / "report.json";
    if (!fs::exists(path)) throw InputError(path.string() + ": no report (did the shard finish?)");
    YAML::Node r;
    try {
        r = YAML::LoadFile(path.string());
    } catch (const YAML::Exception& e) {
        throw InputError(path.string() + ": not a report (" + e.what() + ")");
    }
    if (!r["schema"] || r["schema"].as<std::string>() != "spanbench.report/1") {
        throw InputError(path.string() + ": schema is not spanbench.report/1");
    }
    if (!r["partial"]) {
        throw InputError(path.string() + ": not a partial report (spanbench run --shard K/N)");
    }
    return r;
}

// What every shard of one experiment shares.
std::string Identity(const YAML::Node& r) {
    const YAML::Node& p = r["partial"];
    std::string id = r["name"].as<std::string>() + " " + p["config_hash"].as<std::string>() + " /" +
                     p["count"].as<std::string>() + " " + p["points"].as<std::string>();
    for (const auto& n : p["names"]) id += " " + n.as<std::string>();
    return id;
}

MapSummary MapOf(const YAML::Node& m) {
    MapSummary s;
    s.wires = m["wires"].as<int>();
    s.bytes_per_wire_max = m["bytes_per_wire_max"].as<int>();
    s.raw_wire_cloud_bytes = m["raw_wire_cloud_bytes"].as<long long>();
    s.separation_precision = m["separation_precision"].as<double>();
    s.separation_recall = m["separation_recall"].as<double>();
    return s;
}

void CopyDir(const fs::path& from, const fs::path& to) {
    if (!fs::is_directory(from)) throw InputError(from.string() + ": missing");
    fs::create_directories(to);
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// A folder a shard's run.json names (`world_dir`, `map_dir`): a relative path that stays inside
// the shard, also once symbolic links are resolved; "../../x" or "/x" would copy from outside.
std::string InsideShard(const fs::path& shard, const std::string& rel, const fs::path& file,
                        const char* key) {
    const fs::path p = fs::path(rel).lexically_normal();
    bool inside = !rel.empty() && p.is_relative() && !p.empty() && *p.begin() != "..";
    if (inside) {
        std::error_code ec;
        const fs::path base = fs::weakly_canonical(fs::absolute(shard), ec);
        const fs::path real = fs::weakly_canonical(fs::absolute(shard / p), ec);
        auto b = base.begin(), r = real.begin();
        for (; b != base.end() && !b->empty(); ++b, ++r) {
            if (r == real.end() || *r != *b) inside = false;
        }
        inside = inside && !ec && real != base;
    }
    if (!inside) {
        throw InputError(file.string() + ": " + key + " '" + rel +
                         "' is not a folder inside its shard " + shard.string());
    }
    return p.string();
}

// A run folder is complete when it holds its ground truth and every method's estimate.
void RequireCompleteRun(const fs::path& run_dir, const YAML::Node& parsed) {
    std::vector<std::string> files = {"groundtruth.tum"};
    for (const auto& m : parsed["methods"]) {
        files.push_back("estimate_" + m.first.Scalar() + ".tum");
    }
    for (const std::string& f : files) {
        if (!fs::is_regular_file(run_dir / f)) {
            throw InputError(run_dir.string() + ": an incomplete run folder (no " + f +
                             "); re-run its shard");
        }
    }
}

void Merge(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace

void MergeReports(const std::vector<std::string>& dirs, const std::string& out) {
    try {
        Merge(dirs, out);
    } catch (const YAML::Exception& e) {
        throw InputError("merge: a shard's report lacks a key of spanbench.report/1 (" +
                         std::string(e.what()) + ")");
    }
}

namespace {

void Merge(const std::vector<std::string>& dirs, const std::string& out) {
    if (dirs.empty()) throw InputError("merge: no shard directories");
    std::vector<YAML::Node> reports;
    for (const std::string& d : dirs) {
        if (fs::exists(out) && fs::exists(d) && fs::equivalent(d, out)) {
            throw InputError(d + ": --out must not be one of the shards");
        }
        reports.push_back(LoadReport(d));
        if (Identity(reports.back()) != Identity(reports.front())) {
            throw InputError(d + ": a shard of another experiment than " + dirs.front() +
                             " (name, config, shard count or grid points differ)");
        }
    }
    const YAML::Node& first = reports.front()["partial"];
    const int points = first["points"].as<int>();
    ReportDoc doc;
    doc.name = reports.front()["name"].as<std::string>();
    doc.sim.sensor_firings_per_s = first["sensor_firings_per_s"].as<double>();
    if (reports.front()["paper"]) {
        doc.paper = PaperFromJson(reports.front()["paper"], dirs.front() + "/report.json");
    }
    std::map<int, ReportRun> runs;
    std::map<int, std::string> source;  // point → shard dir
    for (std::size_t i = 0; i < reports.size(); ++i) {
        const YAML::Node& r = reports[i];
        doc.sim.frames += r["sim"]["frames"].as<long long>();
        doc.sim.rays += r["sim"]["rays"].as<long long>();
        doc.sim.firings += r["partial"]["firings"].as<long long>();
        doc.sim.raycast_s += r["partial"]["raycast_s"].as<double>();
        for (const auto& m : r["maps"]) {
            bool known = false;
            for (const ReportMap& k : doc.maps) known = known || k.dir == m["dir"].Scalar();
            if (!known) doc.maps.push_back({m["dir"].as<std::string>(), MapOf(m)});
        }
        for (const auto& entry : r["runs"]) {
            const std::string name = entry["name"].as<std::string>();
            if (!config::Reader::IsId(name)) {  // a run's name is its folder: never "../x"
                throw InputError(dirs[i] + "/report.json: run name '" + name + "' is not an id");
            }
            const fs::path file = fs::path(dirs[i]) / name / "run.json";
            std::string json = Slurp(file);
            if (!json.empty() && json.back() == '\n') json.pop_back();
            ReportRun run = ParseRunEntry(json, file.string());
            if (run.name != name || run.point != entry["point"].as<int>()) {
                throw InputError(file.string() + ": does not match its shard's report.json");
            }
            for (const char* key : {"world_dir", "map_dir"}) {
                InsideShard(dirs[i], run.parsed[key].as<std::string>(), file, key);
            }
            RequireCompleteRun(fs::path(dirs[i]) / name, run.parsed);
            if (source.count(run.point)) {
                throw InputError("point " + std::to_string(run.point) + " (" + name + ") in " +
                                 source[run.point] + " and in " + dirs[i] + " (overlap)");
            }
            source[run.point] = dirs[i];
            runs[run.point] = std::move(run);
        }
    }
    std::string missing;
    int n_missing = 0;
    for (int p = 1; p <= points; ++p) {
        if (runs.count(p)) continue;
        if (++n_missing <= 5) missing += " " + first["names"][p - 1].as<std::string>();
    }
    if (n_missing > 0) {
        throw InputError("merge: " + std::to_string(n_missing) + " of " + std::to_string(points) +
                         " grid points missing:" + missing + (n_missing > 5 ? " ..." : ""));
    }
    // The merged folder holds what the unsharded run's does: copies of every run, world, map.
    // Built in a hidden sibling like run's output and renamed into place when complete, so a
    // failed merge leaves an earlier one as it was and a folder that is not a report is refused.
    io::StagedDir stage(out, "report.json");
    const fs::path staged = stage.path();
    std::map<std::string, bool> copied;
    for (auto& [p, run] : runs) {
        const fs::path from = source[p];
        CopyDir(from / run.name, staged / run.name);
        for (const char* key : {"world_dir", "map_dir"}) {
            const std::string d = run.parsed[key].as<std::string>();
            if (!copied[d]) CopyDir(from / d, staged / d), copied[d] = true;
        }
        doc.runs.push_back(std::move(run));
    }
    WriteReport(doc, staged.string());
    stage.Commit();
}

}  // namespace
}  // namespace spanbench::loop
