// World generation and the world directory on disk (world.yaml + world.ply).
#pragma once

#include <stdexcept>
#include <string>

#include "spanbench/worlds/world.hpp"

namespace spanbench::worlds {

/// The recipe cannot be built as asked (e.g. ground clearance cannot be met).
class GenerationError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Deterministic: the same recipe (and seed) gives the same world, bit for bit.
World GenerateWorld(const WorldRecipe& recipe);

/// Writes DIR/world.yaml and DIR/world.ply atomically (temporary names, then rename).
void SaveWorld(const World& world, const std::string& dir);
/// Reads DIR/world.yaml, regenerates from its resolved recipe and checks that every conductor's
/// stored catenary matches the regenerated one (guards against a generator version change).
World LoadWorld(const std::string& dir);

/// One-screen text summary.
std::string Summary(const World& world);

}  // namespace spanbench::worlds
