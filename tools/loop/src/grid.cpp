// Grid expansion: keys, values, the cross product and the points' names.
#include "spanbench/loop/grid.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "spanbench/common/data_path.hpp"
#include "spanbench/sim/flight_sampler.hpp"

namespace spanbench::loop {

const std::vector<std::pair<std::string, GridType>>& GridKeys() {
    static const std::vector<std::pair<std::string, GridType>> kKeys = {
        {"speed_kmh", GridType::kNumber},
        {"height_offset_m", GridType::kNumber},
        {"lateral_offset_m", GridType::kNumber},
        {"missing_fraction", GridType::kNumber},
        {"map_missing_fraction", GridType::kNumber},
        {"seed", GridType::kInteger},
        {"map_content", GridType::kString},
        {"world", GridType::kString},
        {"world_sample", GridType::kInteger},
        {"flight_pattern", GridType::kString},
        {"conditions", GridType::kString},
        {"start_hold_s", GridType::kNumber},
        {"frames", GridType::kInteger},
    };
    return kKeys;
}

std::string ApplyGridValue(const GridValue& v, PointSettings* s) {
    const double x = v.number ? std::strtod(v.text.c_str(), nullptr) : 0.0;
    if (v.key == "speed_kmh") {
        if (!(x >= 1.0 && x <= 60.0)) return "in [1, 60]";
        s->speed_kmh = x;
    } else if (v.key == "height_offset_m") {
        if (!(std::abs(x) <= 50.0)) return "within ±50";
        s->height_offset_m = x;
    } else if (v.key == "lateral_offset_m") {
        if (!(std::abs(x) <= 100.0)) return "within ±100";
        s->lateral_offset_m = x;
    } else if (v.key == "missing_fraction" || v.key == "map_missing_fraction") {
        if (!(x >= 0.0 && x < 1.0)) return "in [0, 1)";
        (v.key == "missing_fraction" ? s->missing_fraction : s->map_missing_fraction) = x;
    } else if (v.key == "seed") {
        if (v.text.empty() || v.text[0] == '-') return "an integer >= 0";
        s->seed = std::strtoull(v.text.c_str(), nullptr, 10);
    } else if (v.key == "frames") {
        if (!(x == -1.0 || x >= 2.0)) return "-1 (the whole flight) or >= 2";
        s->frames = static_cast<int>(x);
    } else if (v.key == "map_content") {
        localizer::MapContent content;
        if (!localizer::ParseMapContent(v.text, &content)) return "paper or full";
        s->map_content = content;
    } else if (v.key == "world") {
        if (v.text.empty()) return "a world preset path";
        s->world = config::DataPath(v.text);
    } else if (v.key == "world_sample") {
        if (!(x >= 0.0 && x <= 9999.0)) return "a sample index in [0, 9999]";
        s->world_sample = static_cast<int>(x);
    } else if (v.key == "flight_pattern") {
        sim::FlightKind kind;
        if (!sim::ParseFlightKind(v.text, &kind)) return "beside, above, below, over_axis or hover";
        s->flight_pattern = v.text;
    } else if (v.key == "conditions") {
        if (v.text.empty()) return "a conditions file path";
        s->conditions = config::DataPath(v.text);
    } else if (v.key == "start_hold_s") {
        if (!(x >= 0.0 && x <= 600.0)) return "in [0, 600]";
        s->start_hold_s = x;
    } else {
        return "a grid key";
    }
    return "";
}

namespace {

bool Sets(const PointSettings& s, const std::string& key) {
    if (key == "speed_kmh") return s.speed_kmh.has_value();
    if (key == "height_offset_m") return s.height_offset_m.has_value();
    if (key == "lateral_offset_m") return s.lateral_offset_m.has_value();
    if (key == "missing_fraction") return s.missing_fraction.has_value();
    if (key == "map_missing_fraction") return s.map_missing_fraction.has_value();
    if (key == "seed") return s.seed.has_value();
    if (key == "map_content") return s.map_content.has_value();
    if (key == "world") return s.world.has_value();
    if (key == "world_sample") return s.world_sample.has_value();
    if (key == "flight_pattern") return s.flight_pattern.has_value();
    if (key == "conditions") return s.conditions.has_value();
    if (key == "start_hold_s") return s.start_hold_s.has_value();
    if (key == "frames") return s.frames.has_value();
    return false;
}

}  // namespace

std::string PointName(const std::vector<GridValue>& values) {
    std::string name;
    for (const GridValue& v : values) {
        if (!name.empty()) name += "_";
        if (v.key == "run") {
            name += v.text;
        } else if (v.key == "world" || v.key == "conditions") {
            name += v.key + "-" + std::filesystem::path(v.text).stem().string();
        } else {
            name += v.key + "-" + v.text;
        }
    }
    return name.empty() ? "default" : name;
}

std::vector<GridPoint> ExpandGrid(const std::vector<RunSpec>& runs,
                                  const std::vector<GridAxis>& axes, std::size_t max_points) {
    const std::vector<RunSpec> bases = runs.empty() ? std::vector<RunSpec>{{}} : runs;
    // The size first, saturating (six 40-value axes are 4.1e9 points).
    unsigned long long total = bases.size();
    for (const GridAxis& axis : axes) {
        const unsigned long long n = axis.values.size();
        total = n != 0 && total > ~0ull / n ? ~0ull : total * n;
    }
    if (total > max_points) {
        throw GridError{"grid", std::to_string(total) + " points exceed the limit of " +
                                    std::to_string(max_points) +
                                    " (spanbench run --max-points N raises it)"};
    }
    for (const RunSpec& run : bases) {
        for (const GridAxis& axis : axes) {
            if (Sets(run.settings, axis.key)) {
                throw GridError{axis.key, "set both by run '" + run.name + "' and by the grid"};
            }
        }
    }
    std::vector<GridPoint> points;
    std::set<std::string> names;
    for (const RunSpec& run : bases) {
        // Odometer over the axes, the last key fastest.
        std::vector<std::size_t> at(axes.size(), 0);
        for (bool more = true; more;) {
            GridPoint p;
            p.index = static_cast<int>(points.size()) + 1;
            p.settings = run.settings;
            if (!run.name.empty()) p.grid.push_back({"run", run.name, false});
            for (std::size_t a = 0; a < axes.size(); ++a) {
                const GridValue& v = axes[a].values.at(at[a]);
                const std::string bad = ApplyGridValue(v, &p.settings);
                if (!bad.empty()) throw GridError{v.key, "out of range: must be " + bad};
                p.grid.push_back(v);
            }
            p.name = PointName(p.grid);
            if (!names.insert(p.name).second) {
                throw GridError{axes.empty() ? "runs" : "grid",
                                "two points named '" + p.name + "' (names must be unique)"};
            }
            points.push_back(std::move(p));
            more = false;
            for (std::size_t a = axes.size(); a-- > 0;) {
                if (++at[a] < axes[a].values.size()) {
                    more = true;
                    break;
                }
                at[a] = 0;
            }
        }
    }
    return points;
}

std::vector<GridPoint> ShardPoints(const std::vector<GridPoint>& points, int index, int count) {
    std::vector<GridPoint> out;
    for (const GridPoint& p : points) {
        if ((p.index - 1) % count == index - 1) out.push_back(p);
    }
    return out;
}

}  // namespace spanbench::loop
