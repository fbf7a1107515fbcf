// The inputs of an experiment, and its worlds and prior maps: each built once, in grid order,
// and shared by the grid points that use it (a map per world, map content, mapping-flight
// missing fraction and seed); dropped after the last point of the run that needs it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

/// The experiment's files, loaded once.
struct Inputs {
    sim::LidarConfig lidar;
    sim::ImuConfig imu;
    sim::FlightConfig mapping_flight, flight;
    localizer::MapBuildConfig map;
    /// Every conditions file the experiment names (its `conditions:` and a grid's), by path.
    std::map<std::string, sim::Conditions> conditions;
};
Inputs LoadInputs(const ExperimentConfig& c);

/// The conditions file of point `p` (its grid value or the experiment's).
const std::string& ConditionsPathOf(const ExperimentConfig& c, const GridPoint& p);
const sim::Conditions& ConditionsOf(const ExperimentConfig& c, const Inputs& in,
                                    const GridPoint& p);

/// The inspection flight of `p` before the grid's changes: the flight file's, or the flight
/// sampler's draw in the point's `flight_pattern` (from the point's world sample index).
sim::FlightConfig FlightOf(const ExperimentConfig& c, const Inputs& in, const GridPoint& p,
                           const worlds::World& world);

/// A simulated flight; a flight the world cannot host is bad input (InputError naming `source`).
std::unique_ptr<sim::SimulatedFlight> Fly(const worlds::World& world, const sim::FlightSetup& s,
                                          const std::string& source);

/// A progress callback on stderr when `on` and stderr is a terminal (empty otherwise).
std::function<void(int, int)> Progress(bool on, const std::string& what);

struct CachedWorld {
    std::string dir;  ///< relative to the out dir ("world" when the grid has one world)
    worlds::World world;
};

struct CachedMap {
    std::string dir;  ///< relative to the out dir ("map" when the grid has one map)
    localizer::MapContent content = localizer::MapContent::kFull;
    MapResult map;
    MapSummary summary;
};

class ExperimentCache {
  public:
    /// Folder names come from every point of `c` (so shards agree); `run` are the points this
    /// process runs, in grid order.
    ExperimentCache(const ExperimentConfig& c, const Inputs& in, std::vector<GridPoint> run,
                    std::string out, RunOptions options);
    /// Built (and saved into out/<dir>) on first use.
    const CachedWorld& World(const GridPoint& p);
    const CachedMap& Map(const GridPoint& p);
    /// After point `p`: drops what no later point of the run needs.
    void Done(const GridPoint& p);

  private:
    using MapKey = std::tuple<std::string, int, double, std::optional<std::uint64_t>, std::string>;
    std::string WorldOf(const GridPoint& p) const;
    MapKey MapKeyOf(const GridPoint& p) const;

    const ExperimentConfig& c_;
    const Inputs& in_;
    std::vector<GridPoint> run_;
    std::string out_;
    RunOptions options_;
    std::map<std::string, std::string> world_dirs_;
    std::map<MapKey, std::string> map_dirs_;
    std::map<std::string, std::unique_ptr<CachedWorld>> worlds_;
    std::map<MapKey, std::unique_ptr<CachedMap>> maps_;
};

}  // namespace spanbench::loop
