// world.yaml (resolved recipe + ground truth) and world.ply (labelled mesh, wires as tubes).
#include "spanbench/worlds/world_io.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "primitives.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/common/yaml_number.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::worlds {
namespace {

std::string Num(double x) { return yaml::ExactNumber(x); }

void EmitVec(YAML::Emitter& e, const Eigen::Vector3d& v) {
    e << YAML::Flow << YAML::BeginSeq << Num(v.x()) << Num(v.y()) << Num(v.z()) << YAML::EndSeq;
}

void EmitRecipe(YAML::Emitter& e, const WorldRecipe& r) {
    e << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << r.name;
    e << YAML::Key << "seed" << YAML::Value << r.seed;
    e << YAML::Key << "voltage_kv" << YAML::Value << r.voltage_kv;
    e << YAML::Key << "layout" << YAML::Value << r.layout;
    e << YAML::Key << "towers" << YAML::Value << r.towers;
    const std::pair<const char*, double> scalars[] = {
        {"span_m", r.span_m},
        {"span_variation_m", r.span_variation_m},
        {"heading_deg", r.heading_deg},
        {"bundle_spacing_m", r.bundle_spacing_m},
        {"sag_ratio", r.sag_ratio},
        {"horizontal_tension_n", r.horizontal_tension_n},
        {"shield_diameter_m", r.shield_diameter_m},
        {"shield_mass_kg_per_m", r.shield_mass_kg_per_m},
        {"tower_height_m", r.tower_height_m},
        {"base_width_m", r.base_width_m},
        {"insulator_length_m", r.insulator_length_m},
        {"phase_spacing_m", r.phase_spacing_m},
        {"clearance_m", r.clearance_m},
        {"max_extension_m", r.max_extension_m},
        {"tower_zone_radius_m", r.tower_zone_radius_m},
    };
    for (const auto& [key, value] : scalars) e << YAML::Key << key << YAML::Value << Num(value);
    e << YAML::Key << "turns" << YAML::Value << YAML::BeginSeq;
    for (const Turn& t : r.turns) {
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "tower" << YAML::Value << t.tower
          << YAML::Key << "angle_deg" << YAML::Value << Num(t.angle_deg) << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "conductor" << YAML::Value << r.conductor;
    e << YAML::Key << "bundle" << YAML::Value << r.bundle;
    e << YAML::Key << "shield_wires" << YAML::Value << r.shield_wires;
    e << YAML::Key << "clearance_policy" << YAML::Value << r.clearance_policy;
    const TerrainRecipe& t = r.terrain;
    e << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "cell_m" << YAML::Value << Num(t.cell_m);
    e << YAML::Key << "margin_m" << YAML::Value << Num(t.margin_m);
    e << YAML::Key << "base_height_m" << YAML::Value << Num(t.base_height_m);
    e << YAML::Key << "amplitude_m" << YAML::Value << Num(t.amplitude_m);
    e << YAML::Key << "wavelength_m" << YAML::Value << Num(t.wavelength_m);
    e << YAML::Key << "octaves" << YAML::Value << t.octaves;
    e << YAML::Key << "persistence" << YAML::Value << Num(t.persistence) << YAML::EndMap;
    const TreeRecipe& v = r.trees;
    e << YAML::Key << "trees" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "count" << YAML::Value << v.count;
    e << YAML::Key << "min_offset_m" << YAML::Value << Num(v.min_offset_m);
    e << YAML::Key << "max_offset_m" << YAML::Value << Num(v.max_offset_m);
    e << YAML::Key << "min_height_m" << YAML::Value << Num(v.min_height_m);
    e << YAML::Key << "max_height_m" << YAML::Value << Num(v.max_height_m) << YAML::EndMap;
    e << YAML::EndMap;
}

}  // namespace

std::string RecipeYaml(const WorldRecipe& recipe) {
    YAML::Emitter e;
    EmitRecipe(e, recipe);
    return std::string(e.c_str()) + "\n";
}

namespace {

std::string WorldYaml(const World& w) {
    YAML::Emitter e;
    e << YAML::BeginMap;
    e << YAML::Key << "schema" << YAML::Value << "spanbench.world/1";
    e << YAML::Key << "recipe" << YAML::Value;
    EmitRecipe(e, w.recipe);
    e << YAML::Key << "towers" << YAML::Value << YAML::BeginSeq;
    for (const Tower& t : w.towers) {
        e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << t.id;
        e << YAML::Key << "type" << YAML::Value << (t.tension ? "tension" : "suspension");
        e << YAML::Key << "base" << YAML::Value;
        EmitVec(e, t.base);
        e << YAML::Key << "yaw_deg" << YAML::Value << Num(t.yaw * 180.0 / M_PI);
        e << YAML::Key << "height_m" << YAML::Value << Num(t.height_m);
        e << YAML::Key << "extension_m" << YAML::Value << Num(t.extension_m) << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "wires" << YAML::Value << YAML::BeginSeq;
    for (const Wire& wire : w.wires) {
        const Catenary& c = wire.curve;
        e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << wire.id;
        e << YAML::Key << "span" << YAML::Value << wire.span;
        e << YAML::Key << "phase" << YAML::Value << wire.phase;
        e << YAML::Key << "sub" << YAML::Value << wire.sub;
        e << YAML::Key << "label" << YAML::Value << LabelName(wire.label);
        e << YAML::Key << "diameter_m" << YAML::Value << Num(wire.diameter_m);
        e << YAML::Key << "p0" << YAML::Value;
        EmitVec(e, c.p0());
        e << YAML::Key << "p1" << YAML::Value;
        EmitVec(e, c.p1());
        e << YAML::Key << "a" << YAML::Value << Num(c.a());
        e << YAML::Key << "s0" << YAML::Value << Num(c.s0());
        e << YAML::Key << "c" << YAML::Value << Num(c.c());
        e << YAML::Key << "horizontal_length_m" << YAML::Value << Num(c.length());
        e << YAML::Key << "sag_m" << YAML::Value << Num(c.Sag());
        if (c.swing() != 0.0) {  // blow-out of a world derived under wind (conductor_state.hpp)
            e << YAML::Key << "swing_deg" << YAML::Value << Num(c.swing() * 180.0 / M_PI);
        }
        e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "zones" << YAML::Value << YAML::BeginSeq;
    for (const Zone& z : w.zones) {
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "kind" << YAML::Value
          << (z.kind == Zone::Kind::kTower ? "tower" : "span") << YAML::Key << "index"
          << YAML::Value << z.index << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
    return std::string(e.c_str()) + "\n";
}

// Wires as thin 6-sided tubes, rings every 2 m along the span.
Mesh WireTubes(const World& w) {
    Mesh m;
    constexpr int kSides = 6;
    for (const Wire& wire : w.wires) {
        const Catenary& c = wire.curve;
        const int n = std::max(2, static_cast<int>(std::ceil(c.length() / 2.0)));
        const double r = 0.5 * wire.diameter_m;
        const Eigen::Vector3d across(-c.direction().y(), c.direction().x(), 0.0);
        const std::size_t first = m.vertices.size();
        for (int i = 0; i <= n; ++i) {
            const double s = c.length() * i / n;
            const Eigen::Vector3d t =
                Eigen::Vector3d(c.direction().x(), c.direction().y(), c.Slope(s)).normalized();
            const Eigen::Vector3d up = t.cross(across).normalized();
            for (int k = 0; k < kSides; ++k) {
                const double phi = 2.0 * M_PI * k / kSides;
                m.AddVertex(c.Point(s) + r * (std::cos(phi) * across + std::sin(phi) * up));
            }
        }
        for (int i = 0; i < n; ++i) {
            for (int k = 0; k < kSides; ++k) {
                const std::size_t a = first + i * kSides + k;
                const std::size_t b = first + i * kSides + (k + 1) % kSides;
                m.AddTriangle(a, b + kSides, b, wire.label, wire.id);
                m.AddTriangle(a, a + kSides, b + kSides, wire.label, wire.id);
            }
        }
    }
    return m;
}

void WritePly(std::ostream& out, const World& w) {
    Mesh m = w.mesh;
    m.Append(WireTubes(w));
    out << "ply\nformat binary_little_endian 1.0\n"
        << "comment spanbench world '" << w.recipe.name << "' seed " << w.recipe.seed << "\n"
        << "comment label: 1 terrain, 2 tower, 3 insulator, 4 conductor, 5 shield_wire, "
           "6 vegetation; instance: tower, wire or tree id, -1 for terrain and jumpers\n"
        << "element vertex " << m.vertices.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "element face " << m.triangles.size() << "\n"
        << "property list uchar int vertex_indices\nproperty uchar label\nproperty int instance\n"
        << "end_header\n";
    static_assert(sizeof(float) == 4 && sizeof(int) == 4, "PLY needs 32-bit float and int");
    for (const Eigen::Vector3f& v : m.vertices)
        out.write(reinterpret_cast<const char*>(v.data()), 12);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        char rec[1 + 12 + 1 + 4];
        rec[0] = 3;
        std::memcpy(rec + 1, m.triangles[i].data(), 12);
        rec[13] = static_cast<char>(m.labels[i]);
        std::memcpy(rec + 14, &m.instances[i], 4);
        out.write(rec, sizeof(rec));
    }
}

}  // namespace

void SaveWorld(const World& world, const std::string& dir) {
    std::filesystem::create_directories(dir);
    io::WriteAtomically(
        dir + "/world.ply", [&](std::ostream& out) { WritePly(out, world); }, true);
    io::WriteTextAtomically(dir + "/world.yaml", WorldYaml(world));
}

namespace {

// world.ply must be the mesh the recipe regenerates: its header's counts and the file's size.
void CheckPly(const std::string& path, const World& w) {
    io::RequireRegularFile(path);
    std::ifstream in(path, std::ios::binary);
    std::string line;
    long long vertices = -1, faces = -1;
    std::size_t header = 0;
    for (int n = 1; std::getline(in, line) && n < 64; ++n) {
        header += line.size() + 1;
        if (n == 1 && line != "ply") throw io::DataError(path, 1, "not a PLY file");
        std::istringstream ss(line);
        std::string a, b;
        long long count = -1;
        ss >> a >> b >> count;
        if (a == "element" && b == "vertex") vertices = count;
        if (a == "element" && b == "face") faces = count;
        if (line == "end_header") break;
        if (n == 63) throw io::DataError(path, n, "no end_header");
    }
    const std::size_t tubes = WireTubes(w).vertices.size();
    const long long want_v = static_cast<long long>(w.mesh.vertices.size() + tubes);
    if (vertices != want_v || faces < 0) {
        throw io::DataError(path, 0,
                            "element vertex " + std::to_string(vertices) +
                                " does not match the recipe's mesh (" + std::to_string(want_v) +
                                "); regenerate the world");
    }
    const std::uintmax_t want = header + 12ull * vertices + 18ull * faces;
    if (std::filesystem::file_size(path) != want) {
        throw io::DataError(path, 0,
                            "size " + std::to_string(std::filesystem::file_size(path)) +
                                " bytes, header declares " + std::to_string(want) +
                                " (truncated?)");
    }
}

}  // namespace

World LoadWorld(const std::string& dir) {
    const std::string path = dir + "/world.yaml";
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw io::DataError(dir, 0, "no such world directory");
    config::Reader root = config::Reader::FromFile(path);
    // The file is an output of SaveWorld: a key it never writes is a hand edit or a typo.
    for (const auto& kv : root.node()) {
        const std::string key = kv.first.Scalar();
        if (key != "schema" && key != "recipe" && key != "towers" && key != "wires" &&
            key != "trees" && key != "zones") {
            root.Fail(key,
                      "unknown key (world.yaml holds schema, recipe, towers, wires, trees, "
                      "zones)");
        }
    }
    config::Reader recipe_reader = root.Child("recipe");
    World w = GenerateWorld(LoadWorldRecipe(recipe_reader));
    std::vector<config::Reader> wires = root.ChildList("wires");
    if (wires.size() != w.wires.size()) {
        root.Fail("wires", std::to_string(wires.size()) + " conductors, the recipe makes " +
                               std::to_string(w.wires.size()));
    }
    for (std::size_t i = 0; i < wires.size(); ++i) {
        const Catenary& c = w.wires[i].curve;
        double a = 0.0, s0 = 0.0;
        wires[i].Required("a", &a);
        wires[i].Required("s0", &s0);
        if (std::abs(a - c.a()) > 1e-9 * a || std::abs(s0 - c.s0()) > 1e-6) {
            wires[i].Fail("a",
                          "differs from its regenerated catenary (written by another "
                          "generator version?)");
        }
    }
    CheckPly(dir + "/world.ply", w);
    return w;
}

std::string Summary(const World& w) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    const WorldRecipe& r = w.recipe;
    s << "world '" << r.name << "' (seed " << r.seed << "): " << r.voltage_kv << " kV, " << r.layout
      << ", " << r.conductor << " x" << r.bundle << ", " << r.shield_wires << " shield wire(s)\n";
    s << "towers " << w.towers.size() << ":";
    for (const Tower& t : w.towers) {
        s << " " << t.id << (t.tension ? "T" : "S") << "(" << t.height_m << " m)";
    }
    s << "\nspans:";
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < w.towers.size(); ++i) {
        const double len = (w.towers[i + 1].base - w.towers[i].base).head<2>().norm();
        double sag = 0.0;
        for (const Wire& wire : w.wires) {
            if (wire.span == static_cast<int>(i) && wire.phase >= 0)
                sag = std::max(sag, wire.curve.Sag());
        }
        total += len;
        s << " " << i << ": " << len << " m, sag " << sag << " m;";
    }
    s << "\ncorridor " << total << " m, " << w.wires.size() << " wires, " << w.mesh.triangles.size()
      << " triangles, terrain " << w.terrain.nx << "x" << w.terrain.ny << " nodes @ "
      << w.terrain.cell_m << " m, " << w.zones.size() << " zones\n";
    return s.str();
}

}  // namespace spanbench::worlds
