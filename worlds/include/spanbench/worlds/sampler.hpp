// World sampler: recipes drawn across the whole recipe schema (voltage class, layout, bundle,
// shield wires, conductor, span length, turns, terrain, vegetation), each a pure function of
// (seed, index) and each one the generator can build.
//
// The draws follow line design practice, not a preset: the conductor is strung at an everyday
// tension of 15-25 % of its rated tensile strength (so sag grows with the square of the span),
// and a corridor whose longest span cannot keep its ground clearance gets taller towers, as a
// long crossing does. Trees stand outside the right of way (beyond the outer phase plus its
// blow-out and a safety distance), from none to dense forest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/worlds/recipe.hpp"

namespace spanbench::worlds {

struct SampleSpace {
    int min_towers = 4;  ///< towers per corridor (short corridors keep mapping flights short)
    int max_towers = 6;
    double min_span_m = 150.0;  ///< the span range over all classes (each class draws a part)
    double max_span_m = 900.0;
};

/// The terrain and vegetation classes the sampler draws from (reported by `Describe`).
enum class TerrainClass { kFlat, kRolling, kHilly, kSteep };
enum class VegetationClass { kNone, kSparse, kWoodland, kForest };

struct SampledWorld {
    WorldRecipe recipe;  ///< class defaults resolved; GenerateWorld builds it
    TerrainClass terrain = TerrainClass::kFlat;
    VegetationClass vegetation = VegetationClass::kNone;
    double everyday_tension_fraction = 0.0;  ///< horizontal tension / rated tensile strength
    int height_raises = 0;                   ///< 10 m tower-height steps needed for the clearance
};

/// Recipe `index` of the sample with `seed`: reproducible, generated once to check that it
/// builds (throws GenerationError only if no tower height up to the schema's limit clears).
SampledWorld SampleWorld(std::uint64_t seed, int index, const SampleSpace& space = {});
WorldRecipe SampleWorldRecipe(std::uint64_t seed, int index, const SampleSpace& space = {});

/// The name a sampled recipe gets ("sample-<seed>-<index>", index zero-padded to 3).
std::string SampleName(std::uint64_t seed, int index);

const char* TerrainClassName(TerrainClass c);
const char* VegetationClassName(VegetationClass c);

/// One line: class, layout, bundle, shields, conductor, spans, turns, terrain, trees.
std::string Describe(const SampledWorld& s);

}  // namespace spanbench::worlds
