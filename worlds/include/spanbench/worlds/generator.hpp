// World generation from a recipe (the world directory on disk: world_io.hpp).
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

}  // namespace spanbench::worlds
