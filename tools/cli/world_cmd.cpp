// spanbench world --config RECIPE --out DIR [--seed N]
// spanbench world --sample N [--seed S] --out DIR [--flights K] [--flight BASE.yaml]
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "args.hpp"
#include "commands.hpp"
#include "output_claim.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/sim/flight_sampler.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/sampler.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {
namespace {

// N sampled recipes (and K flights each) into DIR/<name>/, with DIR/samples.yaml as the index.
int SampleWorlds(const Args& args) {
    const int count = args.GetInt("sample", 1, 1, 10000);
    const std::uint64_t seed = args.GetSeed("seed", 1);
    // One flight per pattern at most: a pattern's draw is keyed by (seed, world, pattern).
    const int flights =
        args.GetInt("flights", 0, 0, static_cast<int>(sim::AllFlightKinds().size()));
    const std::string out = args.Require("out");
    ClaimOutput(args, "out", kSamplesOutput);
    sim::FlightConfig base;
    if (flights > 0) {
        base = sim::LoadFlightConfigFile(
            args.Get("flight", "configs/flights/inspect_three_towers.yaml"));
    }
    io::StagedDir stage(out, "samples.yaml");
    YAML::Emitter index;
    index << YAML::BeginMap << YAML::Key << "schema" << YAML::Value << "spanbench.samples/1";
    index << YAML::Key << "seed" << YAML::Value << seed;
    index << YAML::Key << "worlds" << YAML::Value << YAML::BeginSeq;
    for (int i = 0; i < count; ++i) {
        const worlds::SampledWorld s = worlds::SampleWorld(seed, i);
        const std::string dir = stage.path() + "/" + s.recipe.name;
        const worlds::World world = worlds::GenerateWorld(s.recipe);
        worlds::SaveWorld(world, dir);
        io::WriteTextAtomically(dir + "/recipe.yaml",
                                "# " + worlds::Describe(s) + "\n" + worlds::RecipeYaml(s.recipe));
        index << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.recipe.name;
        index << YAML::Key << "index" << YAML::Value << i;
        index << YAML::Key << "terrain" << YAML::Value << worlds::TerrainClassName(s.terrain);
        index << YAML::Key << "vegetation" << YAML::Value
              << worlds::VegetationClassName(s.vegetation);
        index << YAML::Key << "flights" << YAML::Value << YAML::BeginSeq;
        for (int k = 0; k < flights; ++k) {
            const auto& kinds = sim::AllFlightKinds();
            const sim::FlightKind kind = kinds[static_cast<std::size_t>(k) % kinds.size()];
            sim::FlightConfig f;
            try {
                f = sim::SampleFlight(base, world, seed, i, kind);
            } catch (const std::invalid_argument& e) {
                throw UsageError("--flight " + args.Get("flight", "(default)") + " in " +
                                 s.recipe.name + ": " + e.what());
            }
            YAML::Emitter e;
            e << sim::FlightConfigToYaml(f);
            io::WriteTextAtomically(dir + "/flight-" + f.name + ".yaml",
                                    std::string(e.c_str()) + "\n");
            index << ("flight-" + f.name + ".yaml");
        }
        index << YAML::EndSeq << YAML::EndMap;
        std::cout << worlds::Describe(s) << "\n";
    }
    index << YAML::EndSeq << YAML::EndMap;
    io::WriteTextAtomically(stage.path() + "/samples.yaml", std::string(index.c_str()) + "\n");
    stage.Commit();
    std::cout << "wrote " << count << " sampled worlds (seed " << seed << ") to " << out << "/\n";
    return 0;
}

}  // namespace

int RunWorld(int argc, char** argv) {
    const Args args(argc, argv, {"config", "out", "seed", "sample", "flights", "flight"},
                    {"force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench world --config RECIPE.yaml --out DIR [--seed N] [--force]\n"
               "       spanbench world --sample N [--seed S] --out DIR [--flights K]\n"
               "                       [--flight BASE.yaml] [--force]\n"
               "Generates towers, catenary spans, terrain and trees; writes DIR/world.yaml\n"
               "(resolved recipe + exact catenary of every conductor) and DIR/world.ply.\n"
               "--sample N: draws N recipes across the whole schema (voltage class, layout,\n"
               "bundle, shield wires, conductor at its everyday tension, spans 150-900 m,\n"
               "turns, flat to steep terrain, no trees to forest), reproducible from (S, index);\n"
               "each into DIR/sample-S-III/ (recipe.yaml, loadable by --config, and the world),\n"
               "indexed in DIR/samples.yaml. --flights K (<= 5) adds K inspection flights per "
               "world\n"
               "(patterns beside, above, below, over_axis, hover in turn; sides, offsets and\n"
               "10-60 km/h drawn, moved clear of ground and trees) from BASE.yaml's towers,\n"
               "ramps and faults (default configs/flights/inspect_three_towers.yaml).\n"
            << kForceHelp;
        return 0;
    }
    if (args.Has("sample")) {
        if (args.Has("config")) throw UsageError("--sample and --config exclude each other");
        return SampleWorlds(args);
    }
    if (args.Has("flights") || args.Has("flight")) {
        throw UsageError("--flights and --flight go with --sample");
    }
    const std::string out = args.Require("out");
    ClaimOutput(args, "out", kWorldOutput);
    worlds::WorldRecipe recipe = worlds::LoadWorldRecipeFile(args.Require("config"));
    recipe.seed = args.GetSeed("seed", recipe.seed);
    const worlds::World world = worlds::GenerateWorld(recipe);
    io::StagedDir stage(out, "world.yaml");  // renamed into place when complete
    worlds::SaveWorld(world, stage.path());
    stage.Commit();
    std::cout << worlds::Summary(world) << "wrote " << out << "/world.yaml, " << out
              << "/world.ply\n";
    return 0;
}

}  // namespace spanbench::cli
