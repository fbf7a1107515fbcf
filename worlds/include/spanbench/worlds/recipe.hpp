// A world recipe: everything the generator needs, with defaults per voltage class.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spanbench::config {
class Reader;
}

namespace spanbench::worlds {

struct Turn {
    int tower = 1;           ///< index of the angle tower (not the first or last)
    double angle_deg = 0.0;  ///< line deviation at that tower, positive to the left
};

struct TerrainRecipe {
    double cell_m = 4.0;           ///< heightfield grid step
    double margin_m = 150.0;       ///< extent beyond the corridor's bounding box
    double base_height_m = 100.0;  ///< mean elevation
    double amplitude_m = 15.0;     ///< fractal noise amplitude (0 = flat)
    double wavelength_m = 500.0;   ///< largest noise feature
    int octaves = 4;
    double persistence = 0.5;  ///< amplitude ratio between octaves
};

struct TreeRecipe {
    int count = 0;
    double min_offset_m = 25.0;  ///< lateral distance from the line axis (right of way)
    double max_offset_m = 80.0;
    double min_height_m = 8.0;
    double max_height_m = 20.0;
};

struct WorldRecipe {
    std::string name = "default";
    std::uint64_t seed = 1;
    int voltage_kv = 220;          ///< 110, 220 or 400: selects the defaults below
    std::string layout = "donau";  ///< donau (double), barrel (double), delta (single)
    int towers = 5;
    double span_m = 375.0;           ///< mean span length
    double span_variation_m = 50.0;  ///< uniform ± variation per span
    double heading_deg = 0.0;        ///< direction of the first span, from east (ENU)
    std::vector<Turn> turns;
    std::string conductor = "acsr_240_40";  ///< acsr_240_40, snowbird, moose
    int bundle = 0;                         ///< sub-conductors per phase (0 = class default)
    double bundle_spacing_m = 0.0;          ///< (0 = class default)
    double sag_ratio = 0.03;            ///< level-span sag / span, used when no tension is given
    double horizontal_tension_n = 0.0;  ///< > 0: a = H / (m g) instead of the sag ratio
    int shield_wires = 1;               ///< 0, 1 or 2 on the tower peaks
    double shield_diameter_m = 0.011;
    double shield_mass_kg_per_m = 0.45;
    double tower_height_m = 0.0;             ///< peak height (0 = class default)
    double base_width_m = 0.0;               ///< footprint side (0 = class default)
    double insulator_length_m = 0.0;         ///< (0 = class default)
    double phase_spacing_m = 0.0;            ///< (0 = class default)
    double clearance_m = 0.0;                ///< ground clearance at max sag (0 = class default)
    std::string clearance_policy = "raise";  ///< raise: extend towers; refuse: error
    double max_extension_m = 15.0;           ///< largest body extension "raise" may add
    double tower_zone_radius_m = 40.0;
    TerrainRecipe terrain;
    TreeRecipe trees;
};

struct ConductorType {
    std::string name;
    double diameter_m = 0.0;
    double mass_kg_per_m = 0.0;
    // Mechanics for the change of state (conductor_state.hpp):
    double area_m2 = 0.0;           ///< total cross-section
    double modulus_pa = 0.0;        ///< final modulus of elasticity E
    double alpha_per_k = 0.0;       ///< coefficient of linear thermal expansion
    double rated_strength_n = 0.0;  ///< rated tensile strength (RTS)
};
/// Throws std::invalid_argument for an unknown name.
ConductorType LookUpConductor(const std::string& name);
/// The shield (earth) wire of a recipe: its diameter and mass, aluminium-clad steel mechanics.
ConductorType ShieldWireType(const WorldRecipe& recipe);

/// Reads and validates a recipe (unknown keys, types, ranges) and fills class defaults.
/// Throws config::ConfigError naming file, line and key.
WorldRecipe LoadWorldRecipe(config::Reader& reader);
WorldRecipe LoadWorldRecipeFile(const std::string& path);
/// Fills the zero "class default" fields from voltage_kv; idempotent.
void ResolveClassDefaults(WorldRecipe& recipe);

}  // namespace spanbench::worlds
