#include "spanbench/worlds/recipe.hpp"

#include <cmath>
#include <stdexcept>

#include "spanbench/common/config_reader.hpp"

namespace spanbench::worlds {
namespace {

struct ClassDefaults {
    int voltage_kv;
    double tower_height_m, base_width_m, insulator_length_m, phase_spacing_m;
    int bundle;
    double bundle_spacing_m, clearance_m;
};

// docs/physical-defaults.md, "Towers and spans".
constexpr ClassDefaults kClasses[] = {
    {110, 35.0, 8.0, 1.6, 4.0, 1, 0.40, 6.4},
    {220, 50.0, 16.0, 2.5, 6.0, 2, 0.40, 7.0},
    {400, 70.0, 20.0, 4.2, 10.0, 4, 0.45, 8.0},
};

const ClassDefaults* FindClass(int kv) {
    for (const auto& c : kClasses) {
        if (c.voltage_kv == kv) return &c;
    }
    return nullptr;
}

void LoadTerrain(config::Reader r, TerrainRecipe& t) {
    r.Optional("cell_m", &t.cell_m);
    r.Check(t.cell_m >= 0.5 && t.cell_m <= 50.0, "cell_m", "in [0.5, 50]");
    r.Optional("margin_m", &t.margin_m);
    // The terrain's node count follows (GenerateTerrain bounds it, naming the figures).
    r.Check(t.margin_m >= 0.0 && t.margin_m <= 5000.0, "margin_m",
            "in [0, 5000] (a VLP-16 sees 100 m)");
    r.Optional("base_height_m", &t.base_height_m);
    r.Check(std::abs(t.base_height_m) <= 9000.0, "base_height_m", "within ±9000");
    r.Optional("amplitude_m", &t.amplitude_m);
    r.Check(t.amplitude_m >= 0.0 && t.amplitude_m <= 2000.0, "amplitude_m", "in [0, 2000]");
    r.Optional("wavelength_m", &t.wavelength_m);
    r.Check(t.wavelength_m >= t.cell_m && t.wavelength_m <= 1e6, "wavelength_m",
            "in [cell_m, 1e6]");
    r.Optional("octaves", &t.octaves);
    r.Check(t.octaves >= 1 && t.octaves <= 10, "octaves", "in [1, 10]");
    r.Optional("persistence", &t.persistence);
    r.Check(t.persistence > 0.0 && t.persistence < 1.0, "persistence", "in (0, 1)");
    r.Finish();
}

void LoadTrees(config::Reader r, TreeRecipe& t) {
    r.Optional("count", &t.count);
    r.Check(t.count >= 0 && t.count <= 10000, "count", "in [0, 10000]");
    r.Optional("min_offset_m", &t.min_offset_m);
    r.Check(t.min_offset_m >= 0.0, "min_offset_m", ">= 0");
    r.Optional("max_offset_m", &t.max_offset_m);
    r.Check(t.max_offset_m > t.min_offset_m, "max_offset_m", "> min_offset_m");
    r.Optional("min_height_m", &t.min_height_m);
    r.Check(t.min_height_m > 0.0, "min_height_m", "> 0");
    r.Optional("max_height_m", &t.max_height_m);
    r.Check(t.max_height_m >= t.min_height_m, "max_height_m", ">= min_height_m");
    r.Finish();
}

}  // namespace

ConductorType LookUpConductor(const std::string& name) {
    // docs/physical-defaults.md, "Conductors".
    // Mechanics (area, final modulus E, thermal expansion α):
    // acsr_240_40: DIN 48204 / EN 50182 243-AL1/39-ST1A, 282.5 mm², 77 GPa, 18.9e-6 /K
    //   (also Kiessling et al., Overhead Power Lines, Springer 2003, conductor tables);
    // snowbird (ACSR 1033.5 kcmil, low steel ratio): 553 mm² (523.7 Al + 29.1 St), 62 GPa,
    //   20.9e-6 /K, the 45/7-class values of the Southwire Overhead Conductor Manual;
    // moose (ACSR 54/7, BS 215-2): 597.0 mm² (528.5 Al + 68.5 St), 69 GPa, 19.3e-6 /K.
    // Rated tensile strength: 240/40 86.5 kN (EN 50182), snowbird about 113 kN (25 500 lbf,
    // Southwire), moose 159.6 kN (BS 215-2).
    if (name == "acsr_240_40") return {name, 0.0219, 0.987, 282.5e-6, 77e9, 18.9e-6, 86.5e3};
    if (name == "snowbird") return {name, 0.0306, 1.657, 552.8e-6, 62e9, 20.9e-6, 113.4e3};
    if (name == "moose") return {name, 0.0318, 2.004, 597.0e-6, 69e9, 19.3e-6, 159.6e3};
    throw std::invalid_argument("unknown conductor '" + name +
                                "' (known: acsr_240_40, snowbird, moose)");
}

ConductorType ShieldWireType(const WorldRecipe& r) {
    // Aluminium-clad steel 20SA (IEC 61232): density 6590 kg/m³, E = 162 GPa, α = 13.0e-6 /K;
    // the area follows from the recipe's mass per metre.
    return {"shield", r.shield_diameter_m, r.shield_mass_kg_per_m, r.shield_mass_kg_per_m / 6590.0,
            162e9, 13.0e-6,
            // 20SA: about 1.2 GPa over the area.
            1.2e9 * r.shield_mass_kg_per_m / 6590.0};
}

void ResolveClassDefaults(WorldRecipe& r) {
    const ClassDefaults* c = FindClass(r.voltage_kv);
    if (!c) throw std::invalid_argument("voltage_kv must be 110, 220 or 400");
    auto fill = [](double& v, double d) {
        if (v == 0.0) v = d;
    };
    fill(r.tower_height_m, c->tower_height_m);
    fill(r.base_width_m, c->base_width_m);
    fill(r.insulator_length_m, c->insulator_length_m);
    fill(r.phase_spacing_m, c->phase_spacing_m);
    fill(r.bundle_spacing_m, c->bundle_spacing_m);
    fill(r.clearance_m, c->clearance_m);
    if (r.bundle == 0) r.bundle = c->bundle;
}

WorldRecipe LoadWorldRecipe(config::Reader& r) {
    WorldRecipe w;
    r.Optional("name", &w.name);
    r.Optional("seed", &w.seed);
    r.Optional("voltage_kv", &w.voltage_kv);
    r.Check(FindClass(w.voltage_kv) != nullptr, "voltage_kv", "110, 220 or 400");
    r.Optional("layout", &w.layout);
    r.Check(w.layout == "donau" || w.layout == "barrel" || w.layout == "delta", "layout",
            "donau, barrel or delta");
    r.Required("towers", &w.towers);
    r.Check(w.towers >= 2 && w.towers <= 200, "towers", "in [2, 200]");
    r.Required("span_m", &w.span_m);
    r.Check(w.span_m >= 50.0 && w.span_m <= 2000.0, "span_m", "in [50, 2000]");
    r.Optional("span_variation_m", &w.span_variation_m);
    r.Check(w.span_variation_m >= 0.0 && w.span_variation_m < 0.5 * w.span_m, "span_variation_m",
            ">= 0 and < span_m / 2");
    r.Optional("heading_deg", &w.heading_deg);
    r.Check(std::abs(w.heading_deg) <= 360.0, "heading_deg", "within ±360");
    for (config::Reader t : r.ChildList("turns")) {
        Turn turn;
        t.Required("tower", &turn.tower);
        t.Check(turn.tower >= 1 && turn.tower <= w.towers - 2, "tower",
                "an inner tower index in [1, towers - 2]");
        t.Required("angle_deg", &turn.angle_deg);
        t.Check(std::abs(turn.angle_deg) <= 60.0 && turn.angle_deg != 0.0, "angle_deg",
                "non-zero and within ±60");
        t.Finish();
        w.turns.push_back(turn);
    }
    r.Optional("conductor", &w.conductor);
    try {
        LookUpConductor(w.conductor);
    } catch (const std::invalid_argument& e) {
        r.Fail("conductor", e.what());
    }
    r.Optional("bundle", &w.bundle);
    r.Check(w.bundle >= 0 && w.bundle <= 4, "bundle", "in [1, 4] (0 = class default)");
    r.Optional("bundle_spacing_m", &w.bundle_spacing_m);
    r.Check(w.bundle_spacing_m >= 0.0 && w.bundle_spacing_m <= 1.0, "bundle_spacing_m",
            "in [0, 1]");
    r.Optional("sag_ratio", &w.sag_ratio);
    r.Check(w.sag_ratio > 0.0 && w.sag_ratio < 0.5, "sag_ratio", "in (0, 0.5)");
    r.Optional("horizontal_tension_n", &w.horizontal_tension_n);
    r.Check(w.horizontal_tension_n >= 0.0, "horizontal_tension_n", ">= 0 (0 = use sag_ratio)");
    r.Optional("shield_wires", &w.shield_wires);
    r.Check(w.shield_wires >= 0 && w.shield_wires <= 2, "shield_wires", "0, 1 or 2");
    r.Optional("shield_diameter_m", &w.shield_diameter_m);
    r.Check(w.shield_diameter_m > 0.0 && w.shield_diameter_m < 0.1, "shield_diameter_m",
            "in (0, 0.1)");
    r.Optional("shield_mass_kg_per_m", &w.shield_mass_kg_per_m);
    r.Check(w.shield_mass_kg_per_m > 0.0, "shield_mass_kg_per_m", "> 0");
    auto dimension = [&r](const char* key, double* field) {
        r.Optional(key, field);
        r.Check(*field >= 0.0 && *field <= 200.0, key, "in [0, 200] (0 = class default)");
    };
    dimension("tower_height_m", &w.tower_height_m);
    dimension("base_width_m", &w.base_width_m);
    dimension("insulator_length_m", &w.insulator_length_m);
    dimension("phase_spacing_m", &w.phase_spacing_m);
    dimension("clearance_m", &w.clearance_m);
    r.Optional("clearance_policy", &w.clearance_policy);
    r.Check(w.clearance_policy == "raise" || w.clearance_policy == "refuse", "clearance_policy",
            "raise or refuse");
    r.Optional("max_extension_m", &w.max_extension_m);
    r.Check(w.max_extension_m >= 0.0 && w.max_extension_m <= 60.0, "max_extension_m", "in [0, 60]");
    r.Optional("tower_zone_radius_m", &w.tower_zone_radius_m);
    r.Check(w.tower_zone_radius_m > 0.0, "tower_zone_radius_m", "> 0");
    LoadTerrain(r.Child("terrain"), w.terrain);
    LoadTrees(r.Child("trees"), w.trees);
    r.Finish();
    ResolveClassDefaults(w);
    r.Check(w.tower_height_m > 3.0 * w.phase_spacing_m, "tower_height_m",
            "> 3 × phase_spacing_m (room for the cross-arms)");
    return w;
}

WorldRecipe LoadWorldRecipeFile(const std::string& path) {
    config::Reader r = config::Reader::FromFile(path);
    return LoadWorldRecipe(r);
}

}  // namespace spanbench::worlds
