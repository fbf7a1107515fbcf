// spanbench merge: shards' partial reports into the report of the whole grid.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/report.hpp"
#include "spanbench/loop/shard_inputs.hpp"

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

// A shard's report.json, read and checked (loop/shard_inputs.hpp).
ShardReport LoadReport(const std::string& dir) {
    const fs::path path = fs::path(dir) / "report.json";
    if (!fs::exists(path)) throw InputError(path.string() + ": no report (did the shard finish?)");
    return ReadShardReport(Slurp(path), path.string());
}

void CopyDir(const fs::path& from, const fs::path& to) {
    if (!fs::is_directory(from)) throw InputError(from.string() + ": missing");
    fs::create_directories(to);
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// A run folder is complete when it holds its ground truth and every method's estimate.
void RequireCompleteRun(const fs::path& run_dir, const RunEntry& entry) {
    std::vector<std::string> files = {"groundtruth.tum"};
    for (const std::string& m : entry.methods) files.push_back("estimate_" + m + ".tum");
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
    std::vector<ShardReport> reports;
    for (const std::string& d : dirs) {
        if (fs::exists(out) && fs::exists(d) && fs::equivalent(d, out)) {
            throw InputError(d + ": --out must not be one of the shards");
        }
        reports.push_back(LoadReport(d));
        if (reports.back().identity != reports.front().identity) {
            throw InputError(d + ": a shard of another experiment than " + dirs.front() +
                             " (name, config, shard count or grid points differ)");
        }
    }
    const ShardReport& first = reports.front();
    ReportDoc doc;
    doc.name = first.name;
    doc.sim.sensor_firings_per_s = first.sensor_firings_per_s;
    if (!first.paper.IsNull())
        doc.paper = PaperFromJson(first.paper, dirs.front() + "/report.json");
    std::map<int, ReportRun> runs;
    std::map<int, RunEntry> entries;
    std::map<int, std::string> source;  // point → shard dir
    for (std::size_t i = 0; i < reports.size(); ++i) {
        const ShardReport& r = reports[i];
        doc.sim.frames += r.frames;
        doc.sim.rays += r.rays;
        doc.sim.firings += r.firings;
        doc.sim.raycast_s += r.raycast_s;
        for (const ShardReport::Map& m : r.maps) {
            bool known = false;
            for (const ReportMap& k : doc.maps) known = known || k.dir == m.dir;
            if (known) continue;
            MapSummary stats;
            stats.wires = m.wires;
            stats.bytes_per_wire_max = m.bytes_per_wire_max;
            stats.raw_wire_cloud_bytes = m.raw_wire_cloud_bytes;
            stats.separation_precision = m.separation_precision;
            stats.separation_recall = m.separation_recall;
            doc.maps.push_back({m.dir, stats});
        }
        for (const ShardReport::Run& in_report : r.runs) {
            const fs::path file = fs::path(dirs[i]) / in_report.name / "run.json";
            RunEntry entry = ReadRunEntry(Slurp(file), file.string());
            if (entry.name != in_report.name || entry.point != in_report.point) {
                throw InputError(file.string() + ": does not match its shard's report.json");
            }
            InsideShard(dirs[i], entry.world_dir, file, "world_dir");
            InsideShard(dirs[i], entry.map_dir, file, "map_dir");
            RequireCompleteRun(fs::path(dirs[i]) / entry.name, entry);
            if (source.count(entry.point)) {
                throw InputError("point " + std::to_string(entry.point) + " (" + entry.name +
                                 ") in " + source[entry.point] + " and in " + dirs[i] +
                                 " (overlap)");
            }
            source[entry.point] = dirs[i];
            runs[entry.point] = ReportRun{entry.point, entry.name, entry.json, entry.parsed};
            entries[entry.point] = std::move(entry);
        }
    }
    const int points = first.points;
    std::string missing;
    int n_missing = 0;
    for (int p = 1; p <= points; ++p) {
        if (runs.count(p)) continue;
        if (++n_missing <= 5) missing += " " + first.names[p - 1];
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
        for (const std::string& d : {entries[p].world_dir, entries[p].map_dir}) {
            if (!copied[d]) CopyDir(from / d, staged / d), copied[d] = true;
        }
        doc.runs.push_back(std::move(run));
    }
    WriteReport(doc, staged.string());
    stage.Commit();
}

}  // namespace
}  // namespace spanbench::loop
