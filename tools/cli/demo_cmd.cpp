// spanbench demo [--out DIR]: the default experiment. Until the closed loop lands it generates
// the default world and prints its summary.
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::cli {

int RunDemo(int argc, char** argv) {
    const Args args(argc, argv, {"out"}, {});
    if (args.help()) {
        std::cout << "usage: spanbench demo [--out out/demo]\nRuns the default experiment.\n";
        return 0;
    }
    const std::string out = args.Get("out", "out/demo");
    const worlds::World world =
        worlds::GenerateWorld(worlds::LoadWorldRecipeFile("worlds/presets/default.yaml"));
    worlds::SaveWorld(world, out + "/world");
    std::cout << worlds::Summary(world) << "wrote " << out << "/world/world.yaml, " << out
              << "/world/world.ply\n";
    return 0;
}

}  // namespace spanbench::cli
