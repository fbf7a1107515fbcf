// The world directory on disk (world.yaml with the exact catenaries + world.ply), and a summary.
#pragma once

#include <string>

#include "spanbench/worlds/world.hpp"

namespace spanbench::worlds {

/// Writes DIR/world.yaml and DIR/world.ply atomically (temporary names, then rename).
void SaveWorld(const World& world, const std::string& dir);
/// Reads DIR/world.yaml, regenerates from its resolved recipe and checks that every conductor's
/// stored catenary matches the regenerated one (guards against a generator version change).
World LoadWorld(const std::string& dir);

/// A recipe as a file `spanbench world --config` loads (every field written, defaults resolved).
std::string RecipeYaml(const WorldRecipe& recipe);

/// One-screen text summary.
std::string Summary(const World& world);

}  // namespace spanbench::worlds
