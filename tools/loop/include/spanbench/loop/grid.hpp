// Experiments as grids: an experiment's `grid:` maps keys to lists of values and its `runs:` are
// explicit named points; the points are the cross product (runs outermost, then the grid keys in
// the order written, the last key fastest), each named from its values ("speed_kmh-20_seed-2").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::loop {

/// What a grid point changes; unset fields keep the flight files' and the experiment's values.
struct PointSettings {
    std::optional<double> speed_kmh, height_offset_m, lateral_offset_m;
    std::optional<double> missing_fraction;      ///< of the live scans (inspection flight)
    std::optional<double> map_missing_fraction;  ///< of the mapping flight
    /// Every random stream of the run: both flights' seeds and the map's pose noise (never the
    /// terrain: that is the world's own seed).
    std::optional<std::uint64_t> seed;
    std::optional<localizer::MapContent> map_content;
    std::optional<std::string> world;  ///< a world preset (recipe) path
    /// A sampled world: index of the experiment's `world_sample_seed` (worlds/sampler.hpp).
    std::optional<int> world_sample;
    /// The inspection flight drawn by the flight sampler (sim/flight_sampler.hpp) in this
    /// pattern, from the flight file's towers, ramps and faults.
    std::optional<std::string> flight_pattern;
    std::optional<std::string> conditions;  ///< a conditions file (both flights)
    std::optional<double> start_hold_s;     ///< the inspection flight's start hold
    std::optional<int> frames;              ///< inspection frames (-1: the whole flight)
};

/// The keys a grid (or an explicit run) may set, and how their values are read.
enum class GridType { kNumber, kInteger, kString };
const std::vector<std::pair<std::string, GridType>>& GridKeys();

/// One value of a grid key: `text` is how the report and the name write it.
struct GridValue {
    std::string key;
    std::string text;    ///< "%g" of a number, or the string
    bool number = true;  ///< false: a string (run, world, map_content)
};

/// One key of `grid:` with its values.
struct GridAxis {
    std::string key;
    std::vector<GridValue> values;
};

/// One entry of `runs:`.
struct RunSpec {
    std::string name;
    PointSettings settings;
};

struct GridPoint {
    int index = 0;  ///< 1-based, in grid order
    std::string name;
    /// The values that named it: {"run", name} when it comes from `runs:`, then the grid keys.
    std::vector<GridValue> grid;
    PointSettings settings;
};

/// Bad grid: `key` is the offending key.
struct GridError {
    std::string key, what;
};

/// Sets `key` to `value` in `settings`; returns "" or what is wrong (the requirement).
std::string ApplyGridValue(const GridValue& value, PointSettings* settings);

/// Grids larger than this are refused before any point is built (`run --max-points`).
constexpr std::size_t kDefaultMaxGridPoints = 100000;

/// The cross product; throws GridError on duplicate names, a key set twice (run and grid) or
/// more than `max_points` points (counted before anything is expanded).
std::vector<GridPoint> ExpandGrid(const std::vector<RunSpec>& runs,
                                  const std::vector<GridAxis>& axes,
                                  std::size_t max_points = kDefaultMaxGridPoints);

/// The name of a point with these values ("default" when there are none): a run's name as is,
/// other keys as key-value (a world by its file's stem), joined by '_'.
std::string PointName(const std::vector<GridValue>& values);

/// The points that shard `index` of `count` runs: index, index + count, ... (1-based).
std::vector<GridPoint> ShardPoints(const std::vector<GridPoint>& points, int index, int count);

}  // namespace spanbench::loop
