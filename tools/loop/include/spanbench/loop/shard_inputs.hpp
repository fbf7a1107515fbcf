// What `spanbench merge` reads from each shard, read and checked before anything is copied: its
// partial report.json and every run folder's run.json (schema spanbench.report/1, loop/report.hpp
// writes both). Nothing here needs the closed loop's libraries, so the fuzz build has it too.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace spanbench::loop {

/// A shard's partial report.json, as the merge uses it.
struct ShardReport {
    std::string name;                ///< the experiment's
    std::string identity;            ///< what every shard of one experiment shares
    int points = 0;                  ///< of the whole grid
    std::vector<std::string> names;  ///< every point's name, in grid order (`points` of them)
    double sensor_firings_per_s = 0.0, raycast_s = 0.0;
    long long frames = 0, rays = 0, firings = 0;
    struct Map {
        std::string dir;
        int wires = 0, bytes_per_wire_max = 0;
        long long raw_wire_cloud_bytes = 0;
        double separation_precision = 0.0, separation_recall = 0.0;
    };
    std::vector<Map> maps;
    struct Run {
        std::string name;  ///< an id: the run's folder in the shard
        int point = 0;     ///< 1-based, at most `points`
    };
    std::vector<Run> runs;
    YAML::Node paper;  ///< the `paper:` block as it is (null: none)
};

/// Reads report.json's text (`path` names it in messages). Throws InputError naming `path` when
/// it is not a partial report of spanbench.report/1 with every field the merge uses, typed.
ShardReport ReadShardReport(const std::string& text, const std::string& path);

/// A run folder's run.json, as the merge uses it.
struct RunEntry {
    std::string json;  ///< the text without its trailing newline
    YAML::Node parsed;
    std::string name;  ///< an id
    int point = 0;
    std::string world_dir, map_dir;    ///< relative to the shard
    std::vector<std::string> methods;  ///< ids: estimate_<method>.tum in the run folder
};

/// Reads run.json's text (`path` names it). Throws InputError naming `path` when it is not the
/// entry of a run of spanbench.report/1 (name and methods ids, world_dir and map_dir strings).
RunEntry ReadRunEntry(const std::string& text, const std::string& path);

/// `rel` (a run.json's `world_dir` or `map_dir`, key `key` of `file`) as a relative folder that
/// stays inside `shard`, also once symbolic links are resolved; InputError otherwise ("../../x"
/// or "/x" would be copied from outside the shard).
std::string InsideShard(const std::filesystem::path& shard, const std::string& rel,
                        const std::filesystem::path& file, const char* key);

}  // namespace spanbench::loop
