#include "flight_input.hpp"

#include <cstdint>

#include "args.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"

namespace spanbench::cli {

std::unique_ptr<sim::FlightReader> OpenRecordedFlight(const std::string& dir) {
    try {
        return std::make_unique<sim::FlightReader>(dir);
    } catch (const io::DataError&) {
        throw;  // names the file and what is wrong
    } catch (const config::ConfigError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw UsageError(dir + ": not a complete recorded flight (" + e.what() + ")");
    }
}

void RequireWorldOfFlight(const worlds::World& world, const std::string& world_dir,
                          const sim::FlightReader& flight) {
    const std::string meta_path = flight.dir() + "/meta.yaml";
    config::Reader meta = config::Reader::FromFile(meta_path);
    config::Reader w = meta.Child("world");
    std::string name;
    std::uint64_t seed = 0;
    w.Required("name", &name);
    w.Required("seed", &seed);
    if (name == world.recipe.name && seed == world.recipe.seed) return;
    throw UsageError("--world " + world_dir + ": world '" + world.recipe.name + "' (seed " +
                     std::to_string(world.recipe.seed) + "), but " + meta_path +
                     " was recorded over '" + name + "' (seed " + std::to_string(seed) + ")");
}

}  // namespace spanbench::cli
