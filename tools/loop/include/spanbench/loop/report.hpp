// The experiment's report (report.json, schema spanbench.report/1; report.md; sweep.csv and
// summary.csv with their plot) assembled from the runs' entries as report.json holds them, so
// that `spanbench merge` of shards writes the report the unsharded run writes; the summary over
// seeds (mean and Student-t 95 % interval per grid point).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/paper.hpp"

namespace spanbench::loop {

/// One run's entry: its JSON text (RunEntryJson) and the same parsed.
struct ReportRun {
    int point = 0;
    std::string name;
    std::string json;
    YAML::Node parsed;
};

struct ReportMap {
    std::string dir;  ///< relative to the out dir
    MapSummary stats;
};

/// A shard's report: which shard, and what the merge needs to check and sum.
struct ShardInfo {
    int index = 0, count = 0;
    int points = 0;  ///< of the whole grid
    std::string config_hash;
    std::vector<std::string> names;  ///< every point's name, in grid order
};

struct ReportDoc {
    std::string name;
    SimSummary sim;
    std::vector<ReportMap> maps;
    std::vector<ReportRun> runs;  ///< in grid order
    std::optional<ShardInfo> partial;
    std::optional<PaperReference> paper;  ///< the experiment's `paper:` block
};

/// Parses an entry's text (InputError naming `source` when it is not one).
ReportRun ParseRunEntry(const std::string& json, const std::string& source);

/// The maps the runs use, in order of first use (InputError for a run's map without stats).
std::vector<ReportMap> MapsByFirstUse(const ReportDoc& doc);

/// report.json: `map` is the first run's map, `maps` every map in order of first use, the runs'
/// entries as they are, `summary` when the runs span two or more seeds, `partial` for a shard.
std::string ReportJson(const ReportDoc& doc);
/// report.md: the same figures as tables (mean ± ci95 with seeds), then the figures.
std::string ReportMarkdown(const ReportDoc& doc, const std::vector<std::string>& figures);
/// report.json, report.md and (more than one run, not a shard) sweep.csv, summary.csv and
/// sweep_ate.png into `out`, whose run folders are already there.
void WriteReport(const ReportDoc& doc, const std::string& out);

/// The summary: runs whose `grid` values agree but for `seed`, with the mean and the half-width
/// of the Student-t 95 % interval over their seeds of every number (frame_ms aside).
struct SummaryPoint {
    std::string name;
    std::vector<GridValue> grid;  ///< the grid values but the seed
    std::vector<std::string> seeds, runs;
    YAML::Node mean, ci95;  ///< trees shaped as a run entry's numbers
    /// Per method with a NEES in every run: Bar-Shalom's ANEES test over the seeds (3 dof).
    std::vector<std::pair<std::string, AneesTest>> anees;
};
/// Empty unless the runs carry two or more distinct seeds in their `grid`.
std::vector<SummaryPoint> Summarize(const std::vector<ReportRun>& runs);

/// t(0.975, dof): the Student-t quantile of a two-sided 95 % interval (dof >= 1).
double StudentT975(int dof);
/// Mean and 95 % half-width t·s/√n of `values` (half-width NaN for fewer than two).
std::pair<double, double> MeanCi95(const std::vector<double>& values);

/// Merges shards' partial reports (spanbench run --shard) into `out`: copies their run folders,
/// worlds and maps, and writes the report the unsharded run writes. Throws InputError on
/// anything but the partial reports of one experiment that cover every point exactly once.
void MergeReports(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace spanbench::loop
