// The world sampler (sampler.hpp): a recipe per (seed, index), drawn class by class.
#include "spanbench/worlds/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/random.hpp"

namespace spanbench::worlds {
namespace {

constexpr std::uint64_t kSampleStream = 0x5a3b1e;
constexpr double kGravity = 9.80665;

template <class T, std::size_t N>
const T& Pick(random::Stream& s, const T (&choices)[N]) {
    return choices[std::min<std::size_t>(N - 1, static_cast<std::size_t>(s.Uniform() * N))];
}

// Log-uniform in [lo, hi]: short and long spans equally likely per octave.
double LogUniform(random::Stream& s, double lo, double hi) {
    return lo * std::exp(s.Uniform() * std::log(hi / lo));
}

struct ClassSpans {
    int kv;
    double lo, hi;  ///< span range of the class [m]
};
// Typical span ranges per class (longer for higher voltage, whose taller towers carry longer
// spans); the 400 kV class reaches the long crossings.
constexpr ClassSpans kSpans[] = {{110, 150.0, 450.0}, {220, 200.0, 650.0}, {400, 250.0, 900.0}};

void DrawTerrain(random::Stream& s, SampledWorld& out) {
    TerrainRecipe& t = out.recipe.terrain;
    out.terrain = static_cast<TerrainClass>(std::min(3, static_cast<int>(s.Uniform() * 4)));
    switch (out.terrain) {
        case TerrainClass::kFlat:
            t.amplitude_m = s.Uniform(0.5, 3.0), t.wavelength_m = s.Uniform(600, 1200);
            t.octaves = 2;
            break;
        case TerrainClass::kRolling:
            t.amplitude_m = s.Uniform(5.0, 15.0), t.wavelength_m = s.Uniform(500, 900);
            t.octaves = 3;
            break;
        case TerrainClass::kHilly:
            t.amplitude_m = s.Uniform(15.0, 30.0), t.wavelength_m = s.Uniform(400, 800);
            t.octaves = 4;
            break;
        case TerrainClass::kSteep:
            t.amplitude_m = s.Uniform(30.0, 50.0), t.wavelength_m = s.Uniform(300, 600);
            t.octaves = 5;
            break;
    }
    t.margin_m = 150.0;
    t.base_height_m = s.Uniform(50.0, 800.0);
}

// Trees outside the right of way: beyond the outer phase, its blow-out in a storm (about
// 30 degrees of the longest span's sag) and a safety distance.
void DrawTrees(random::Stream& s, double corridor_m, double longest_sag_m, SampledWorld& out) {
    WorldRecipe& r = out.recipe;
    out.vegetation = static_cast<VegetationClass>(std::min(3, static_cast<int>(s.Uniform() * 4)));
    constexpr double kPerHectare[] = {0.0, 2.0, 10.0, 40.0};
    const double outer_m = 1.7 * r.phase_spacing_m + 0.5 * r.bundle_spacing_m;
    TreeRecipe& t = r.trees;
    t.min_height_m = s.Uniform(8.0, 15.0);
    t.max_height_m = t.min_height_m + s.Uniform(5.0, 13.0);
    // The crown's edge (its radius is 0.22 of the height, as the generator grows it) outside the
    // margin.
    t.min_offset_m = outer_m + 0.5 * longest_sag_m + 0.22 * t.max_height_m + s.Uniform(3.0, 12.0);
    t.max_offset_m = t.min_offset_m + s.Uniform(30.0, 70.0);
    const double hectares = 2.0 * (t.max_offset_m - t.min_offset_m) * corridor_m / 1e4;
    t.count = std::min(
        10000,
        static_cast<int>(std::lround(kPerHectare[static_cast<int>(out.vegetation)] * hectares)));
}

SampledWorld Draw(std::uint64_t seed, int index, const SampleSpace& space) {
    random::Stream s(random::Key(seed, kSampleStream, static_cast<std::uint64_t>(index)));
    SampledWorld out;
    WorldRecipe& r = out.recipe;
    r.name = SampleName(seed, index);
    r.seed = (s.NextU64() >> 33) + 1;
    const ClassSpans& cls = Pick(s, kSpans);
    r.voltage_kv = cls.kv;
    constexpr const char* kLayouts[] = {"donau", "barrel", "delta"};
    r.layout = Pick(s, kLayouts);
    // Bundles per class: single or twin at 110 kV, mostly twin at 220 kV, twin to quad at 400.
    constexpr int k110[] = {1, 1, 1, 2}, k220[] = {1, 2, 2, 3}, k400[] = {2, 3, 4, 4};
    r.bundle = cls.kv == 110 ? Pick(s, k110) : cls.kv == 220 ? Pick(s, k220) : Pick(s, k400);
    constexpr const char* k220Conductors[] = {"acsr_240_40", "acsr_240_40", "snowbird"};
    constexpr const char* k400Conductors[] = {"snowbird", "moose"};
    r.conductor = cls.kv == 110   ? "acsr_240_40"
                  : cls.kv == 220 ? Pick(s, k220Conductors)
                                  : Pick(s, k400Conductors);
    constexpr int kShields[] = {0, 1, 1, 2};
    r.shield_wires = Pick(s, kShields);
    r.towers = space.min_towers +
               std::min(space.max_towers - space.min_towers,
                        static_cast<int>(s.Uniform() * (space.max_towers - space.min_towers + 1)));
    const double lo = std::max(cls.lo, space.min_span_m), hi = std::min(cls.hi, space.max_span_m);
    r.span_m = lo < hi ? LogUniform(s, lo, hi) : LogUniform(s, space.min_span_m, space.max_span_m);
    r.span_variation_m = s.Uniform(0.0, 0.15) * r.span_m;
    r.heading_deg = s.Uniform(-180.0, 180.0);
    constexpr int kTurns[] = {0, 0, 1, 2};
    const int turns = std::min(Pick(s, kTurns), r.towers - 2);
    for (int k = 0; k < turns; ++k) {
        Turn t;
        t.tower = 1 + static_cast<int>(s.Uniform() * (r.towers - 2));
        t.angle_deg = (s.Bernoulli(0.5) ? 1.0 : -1.0) * s.Uniform(5.0, 40.0);
        bool taken = false;
        for (const Turn& u : r.turns) taken = taken || u.tower == t.tower;
        if (!taken) r.turns.push_back(t);
    }
    std::sort(r.turns.begin(), r.turns.end(),
              [](const Turn& a, const Turn& b) { return a.tower < b.tower; });
    // Everyday tension: 15-25 % of the rated strength (CIGRE's safe design tensions for
    // damped conductors); the catenary parameter H / (m g) follows, and with it a sag that
    // grows with the square of the span.
    const ConductorType c = LookUpConductor(r.conductor);
    out.everyday_tension_fraction = s.Uniform(0.15, 0.25);
    r.horizontal_tension_n = out.everyday_tension_fraction * c.rated_strength_n;
    ResolveClassDefaults(r);
    DrawTerrain(s, out);
    const double longest = r.span_m + r.span_variation_m;
    const double longest_sag =
        longest * longest / (8.0 * r.horizontal_tension_n / (c.mass_kg_per_m * kGravity));
    DrawTrees(s, r.span_m * (r.towers - 1), longest_sag, out);
    r.terrain.cell_m = r.span_m * (r.towers - 1) > 2500.0 ? 5.0 : 4.0;
    r.max_extension_m = 15.0;
    return out;
}

}  // namespace

std::string SampleName(std::uint64_t seed, int index) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "sample-%llu-%03d", static_cast<unsigned long long>(seed),
                  index);
    return buf;
}

SampledWorld SampleWorld(std::uint64_t seed, int index, const SampleSpace& space) {
    if (index < 0) throw std::invalid_argument("sample index must be >= 0");
    if (space.min_towers < 2 || space.max_towers < space.min_towers || space.max_towers > 200 ||
        !(space.min_span_m >= 50.0) || !(space.max_span_m > space.min_span_m) ||
        space.max_span_m > 2000.0) {
        throw std::invalid_argument("sample space: towers in [2, 200], spans within [50, 2000] m");
    }
    SampledWorld out = Draw(seed, index, space);
    // A span that cannot keep its clearance with the class's towers gets taller ones (10 m
    // steps), as long crossings do; the body extensions of the generator do the rest.
    for (;; ++out.height_raises) {
        try {
            GenerateWorld(out.recipe);
            return out;
        } catch (const GenerationError&) {
            if (out.recipe.tower_height_m + 10.0 > 200.0) throw;
            out.recipe.tower_height_m += 10.0;
        }
    }
}

WorldRecipe SampleWorldRecipe(std::uint64_t seed, int index, const SampleSpace& space) {
    return SampleWorld(seed, index, space).recipe;
}

const char* TerrainClassName(TerrainClass c) {
    switch (c) {
        case TerrainClass::kFlat:
            return "flat";
        case TerrainClass::kRolling:
            return "rolling";
        case TerrainClass::kHilly:
            return "hilly";
        case TerrainClass::kSteep:
            return "steep";
    }
    return "?";
}

const char* VegetationClassName(VegetationClass c) {
    switch (c) {
        case VegetationClass::kNone:
            return "none";
        case VegetationClass::kSparse:
            return "sparse";
        case VegetationClass::kWoodland:
            return "woodland";
        case VegetationClass::kForest:
            return "forest";
    }
    return "?";
}

std::string Describe(const SampledWorld& s) {
    const WorldRecipe& r = s.recipe;
    char buf[320];
    std::snprintf(buf, sizeof(buf),
                  "%s: %d kV %s, bundle %d, %d shield, %s at %.0f %% RTS, %d towers, spans "
                  "%.0f +- %.0f m, %zu turns, %s terrain (%.0f m), %s (%d trees), towers %.0f m",
                  r.name.c_str(), r.voltage_kv, r.layout.c_str(), r.bundle, r.shield_wires,
                  r.conductor.c_str(), 100.0 * s.everyday_tension_fraction, r.towers, r.span_m,
                  r.span_variation_m, r.turns.size(), TerrainClassName(s.terrain),
                  r.terrain.amplitude_m, VegetationClassName(s.vegetation), r.trees.count,
                  r.tower_height_m);
    return buf;
}

}  // namespace spanbench::worlds
