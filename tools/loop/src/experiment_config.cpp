#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "method_variants.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/sim/flight.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

void RequireFile(config::Reader& r, const std::string& key, const std::string& path) {
    r.Check(std::filesystem::exists(path), key, "an existing file (not found: " + path + ")");
    r.Check(std::filesystem::is_regular_file(path), key, "a file (" + path + " is not one)");
}

// A file cut short (a copy or an editor killed mid-way) is no experiment, though what is left
// may parse: its last line has no line break (a cut mid-line), or it ends before the section
// that says what runs (`runs:` and `grid:` come last). The first is refused here, naming the
// last line; the number of lines is where the second's message points.
int LinesOfCompleteFile(const std::string& path) {
    const std::string text = io::ReadFileBytes(path);
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    if (!text.empty() && text.back() != '\n') {
        throw config::ConfigError(path, lines + 1, "",
                                  "the last line has no line break: a file cut short? (an "
                                  "experiment file ends with a newline)");
    }
    return lines;
}

std::string FormatNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", x);
    return buf;
}

// One value of `key` read from `r` (a run's scalar or a grid list's element) as a GridValue.
template <class T>
GridValue ValueOf(const std::string& key, const T& x) {
    if constexpr (std::is_same_v<T, std::string>) {
        return {key, x, false};
    } else if constexpr (std::is_integral_v<T>) {
        return {key, std::to_string(x), true};
    } else {
        return {key, FormatNumber(x), true};
    }
}

// Validates `v` (range, an existing world file, the flight's lateral minimum) against `key`.
void CheckValue(config::Reader& r, const std::string& key, const GridValue& v,
                bool inspection_flight, PointSettings* s) {
    const std::string bad = ApplyGridValue(v, s);
    r.Check(bad.empty(), key, bad);
    if (key == "world") RequireFile(r, key, *s->world);
    if (key == "conditions") RequireFile(r, key, *s->conditions);
    if (key == "lateral_offset_m" && inspection_flight) {
        r.Check(*s->lateral_offset_m >= 5.0, key, "in [5, 100] (hard minimum 5 m)");
    }
}

// The keys of a `runs:` entry beside its name: each a scalar.
void ReadRunKeys(config::Reader& run, bool inspection, PointSettings* s) {
    for (const auto& [key, type] : GridKeys()) {
        if (!run.Has(key)) continue;
        GridValue v;
        if (type == GridType::kString) {
            std::string x;
            run.Optional(key, &x);
            v = ValueOf(key, x);
        } else if (type == GridType::kInteger) {
            long long x = 0;
            run.Optional(key, &x);
            v = ValueOf(key, x);
        } else {
            double x = 0.0;
            run.Optional(key, &x);
            // As before grids: speed 0 and a negative missing fraction mean the flight's.
            if ((key == "speed_kmh" && x == 0.0) || (key == "missing_fraction" && x < 0.0)) {
                continue;
            }
            v = ValueOf(key, x);
        }
        CheckValue(run, key, v, inspection, s);
    }
}

template <class T>
std::vector<GridValue> ReadAxis(config::Reader& g, const std::string& key) {
    std::vector<T> xs;
    g.Optional(key, &xs);
    g.Check(!xs.empty(), key, "a non-empty list");
    std::vector<GridValue> out;
    for (const T& x : xs) out.push_back(ValueOf(key, x));
    return out;
}

std::vector<GridAxis> ReadGrid(config::Reader& g, bool inspection) {
    std::vector<GridAxis> axes;
    for (const auto& kv : g.node()) {
        const std::string key = kv.first.as<std::string>();
        const auto it = std::find_if(GridKeys().begin(), GridKeys().end(),
                                     [&key](const auto& k) { return k.first == key; });
        if (it == GridKeys().end()) {
            std::string known;
            for (const auto& k : GridKeys()) known += (known.empty() ? "" : ", ") + k.first;
            g.Fail(key, "unknown grid key (grid keys: " + known + ")");
        }
        GridAxis axis{key, {}};
        if (it->second == GridType::kString) {
            axis.values = ReadAxis<std::string>(g, key);
        } else if (it->second == GridType::kInteger) {
            axis.values = ReadAxis<long long>(g, key);
        } else {
            axis.values = ReadAxis<double>(g, key);
        }
        std::set<std::string> seen;
        for (const GridValue& v : axis.values) {
            PointSettings scratch;
            CheckValue(g, key, v, inspection, &scratch);
            g.Check(seen.insert(v.text).second, key, "distinct values ('" + v.text + "' twice)");
        }
        axes.push_back(std::move(axis));
    }
    g.Finish();
    return axes;
}

// FNV-1a of the file's bytes, hex: what shards of one experiment share.
std::string HashOfFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;
    for (char ch; in.get(ch);) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    char buf[24];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

}  // namespace

ExperimentConfig LoadExperimentConfigFile(const std::string& given, std::size_t max_points) {
    const std::string path = config::DataPath(given);
    config::Reader r = config::Reader::FromFile(path);
    const int lines = LinesOfCompleteFile(path);
    ExperimentConfig c;
    r.Optional("name", &c.name);
    for (auto [key, field] :
         {std::pair{"world", &c.world}, std::pair{"sensor", &c.sensor}, std::pair{"imu", &c.imu},
          std::pair{"mapping_flight", &c.mapping_flight}, std::pair{"flight", &c.flight}}) {
        r.Optional(key, field);
        *field = config::DataPath(*field);
        RequireFile(r, key, *field);
    }
    r.Optional("conditions", &c.conditions);
    c.conditions = config::DataPath(c.conditions);
    RequireFile(r, "conditions", c.conditions);
    r.Optional("world_sample_seed", &c.world_sample_seed);
    std::string noise = MapNoiseModelName(c.map_noise.model);
    r.Optional("map_noise", &noise);
    r.Check(ParseMapNoiseModel(noise, &c.map_noise.model), "map_noise", "survey or iid");
    if (r.Has("map_survey")) LoadSurveyNoise(r.Child("map_survey"), &c.map_noise);
    r.Optional("localizer_configs", &c.localizer_configs);
    c.localizer_configs = config::DataPath(c.localizer_configs);
    if (r.Has("methods")) ReadMethods(r, &c);
    for (const std::string& m : c.methods) {
        bool variant = false;
        for (const MethodVariant& v : c.variants) variant = variant || v.name == m;
        for (const ExternalMethod& x : c.external) variant = variant || x.name == m;
        if (!variant) RequireFile(r, "methods", c.localizer_configs + "/" + m + ".yaml");
    }
    RequireFile(r, "localizer_configs", c.localizer_configs + "/map.yaml");
    r.Optional("frames", &c.frames);
    r.Check(c.frames == -1 || c.frames >= 2, "frames", "-1 (all) or >= 2");
    r.Optional("score_first_frame", &c.score_first_frame);
    r.Check(c.score_first_frame >= 0 && (c.frames == -1 || c.score_first_frame <= c.frames - 2),
            "score_first_frame", ">= 0 and at least 2 frames before `frames`");
    r.Optional("mapping_frames", &c.mapping_frames);
    r.Check(c.mapping_frames == -1 || c.mapping_frames >= 10, "mapping_frames",
            "-1 (all) or >= 10");
    r.Optional("map_noise_m", &c.map_noise.frame_sigma_m);
    r.Check(c.map_noise.frame_sigma_m >= 0.0 && c.map_noise.frame_sigma_m <= 10.0, "map_noise_m",
            "in [0, 10]");
    r.Optional("map_noise_deg", &c.map_noise.frame_sigma_deg);
    r.Check(c.map_noise.frame_sigma_deg >= 0.0 && c.map_noise.frame_sigma_deg <= 10.0,
            "map_noise_deg", "in [0, 10]");
    std::string content = localizer::MapContentName(c.map_content);
    r.Optional("map_content", &content);
    r.Check(localizer::ParseMapContent(content, &c.map_content), "map_content", "paper or full");
    if (r.Optional("snapshot_frame", &c.snapshot_frame)) {
        r.Check(c.snapshot_frame >= -1, "snapshot_frame", "-1 (no snapshot) or a frame >= 0");
        c.snapshot_frame_file = path;
        c.snapshot_frame_line = r.node()["snapshot_frame"].Mark().line + 1;
    }
    r.Optional("confident_error_m", &c.confident_error_m);
    r.Check(c.confident_error_m > 0.0, "confident_error_m", "> 0");
    if (r.Has("integrity")) {
        config::Reader g = r.Child("integrity");
        g.Optional("risk", &c.integrity.risk);
        g.Check(c.integrity.risk > 0.0 && c.integrity.risk < 1.0, "risk", "in (0, 1)");
        g.Optional("horizontal_alert_m", &c.integrity.horizontal_alert_m);
        g.Check(c.integrity.horizontal_alert_m > 0.0, "horizontal_alert_m", "> 0");
        g.Optional("vertical_alert_m", &c.integrity.vertical_alert_m);
        g.Check(c.integrity.vertical_alert_m > 0.0, "vertical_alert_m", "> 0");
        g.Finish();
    }
    const bool inspection =
        sim::LoadFlightConfigFile(c.flight).pattern == sim::FlightPattern::kInspection;
    if (r.Has("runs")) {
        r.Check(!r.ChildList("runs").empty(), "runs", "a non-empty list (or only a `grid:`)");
    }
    for (config::Reader run : r.ChildList("runs")) {
        RunSpec s;
        run.Required("name", &s.name);
        for (const RunSpec& other : c.runs) run.Check(other.name != s.name, "name", "unique");
        // The experiment's own folders: worlds and maps sit beside the runs.
        const bool reserved = s.name == "world" || s.name == "map" ||
                              s.name.rfind("world_", 0) == 0 || s.name.rfind("map_", 0) == 0 ||
                              s.name.find('/') != std::string::npos || s.name.empty() ||
                              s.name[0] == '.';
        run.Check(!reserved, "name",
                  "not 'world', 'map', world_* or map_* (the experiment's own folders), no '/' "
                  "and no leading '.'");
        ReadRunKeys(run, inspection, &s.settings);
        run.Finish();
        c.runs.push_back(s);
    }
    if (r.Has("grid")) {
        config::Reader g = r.Child("grid");
        c.grid = ReadGrid(g, inspection);
        try {
            c.points = ExpandGrid(c.runs, c.grid, max_points);
        } catch (const GridError& e) {
            g.Fail(e.key == "grid" ? "" : e.key, e.what);
        }
    } else {
        try {
            c.points = ExpandGrid(c.runs, c.grid, max_points);
        } catch (const GridError& e) {
            r.Fail("runs", e.what);
        }
    }
    // Worlds are saved by their file's stem: two presets of one stem would share a folder.
    std::map<std::string, std::string> stems, condition_stems;
    for (const GridPoint& p : c.points) {
        // Maps are saved by the conditions file's stem too.
        const std::string cond = p.settings.conditions.value_or(c.conditions);
        const auto [ct, cfresh] = condition_stems.emplace(fs::path(cond).stem().string(), cond);
        r.Check(cfresh || ct->second == cond, "conditions",
                "files with distinct file names (" + ct->second + ", " + cond + ")");
        r.Check(!(p.settings.world && p.settings.world_sample), "world_sample",
                "not beside `world` in one point (a point flies one world)");
        if (p.settings.world_sample) continue;
        const std::string world = p.settings.world.value_or(c.world);
        const auto [it, fresh] = stems.emplace(fs::path(world).stem().string(), world);
        r.Check(fresh || it->second == world, "world",
                "presets with distinct file names (" + it->second + ", " + world + ")");
    }
    // A snapshot beyond a run's last frame was drawn at the last one: refused here where the
    // run's frames are written, else once its flight is planned (RunInspection).
    for (const GridPoint& p : c.points) {
        const int frames = p.settings.frames.value_or(c.frames);
        r.Check(c.snapshot_frame_line == 0 || frames == -1 || c.snapshot_frame < frames,
                "snapshot_frame",
                "-1 (no snapshot) or below the " + std::to_string(frames) + " frames of run '" +
                    p.name + "'");
    }
    if (r.Has("paper")) {
        config::Reader paper = r.Child("paper");
        c.paper = ReadPaperReference(paper, c.methods, c.points);
    }
    c.source_hash = HashOfFile(path);
    r.Finish();
    // Last: every other error (a typo such as `run:`) names its own key first.
    if (!r.Has("runs") && !r.Has("grid")) {
        throw config::ConfigError(path, lines, "runs",
                                  "missing: an experiment says what it runs, `runs:` or `grid:` "
                                  "(neither is there: a file cut short?)");
    }
    return c;
}

}  // namespace spanbench::loop
