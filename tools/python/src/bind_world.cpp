// Worlds: generated from a recipe (a preset or any recipe file), drawn by the sampler (as
// `spanbench world --sample`), loaded from and saved to a world folder.
#include <pybind11/stl.h>

#include "convert.hpp"
#include "objects.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/recipe.hpp"
#include "spanbench/worlds/sampler.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::python {
namespace {

// A sampled world's description, written at the top of its recipe.yaml as the CLI writes it.
struct SampledWorld : World {
    std::string description;
};

std::shared_ptr<World> Generate(const std::string& recipe, std::optional<std::uint64_t> seed) {
    worlds::WorldRecipe r = worlds::LoadWorldRecipeFile(recipe);
    if (seed) r.seed = *seed;
    auto w = std::make_shared<World>();
    w->world = worlds::GenerateWorld(r);
    return w;
}

std::shared_ptr<World> Load(const std::string& dir) {
    auto w = std::make_shared<World>();
    w->world = worlds::LoadWorld(dir);
    w->dir = dir;
    return w;
}

std::shared_ptr<World> Sample(int index, std::uint64_t seed) {
    Require(index >= 0, "index", "must be >= 0");
    const worlds::SampledWorld s = worlds::SampleWorld(seed, index);
    auto w = std::make_shared<SampledWorld>();
    w->world = worlds::GenerateWorld(s.recipe);
    w->description = worlds::Describe(s);
    return w;
}

void Save(World& w, const std::string& out, bool force) {
    ClaimOut(out, force);
    io::StagedDir stage(out, "world.yaml");
    worlds::SaveWorld(w.world, stage.path());
    if (const auto* s = dynamic_cast<const SampledWorld*>(&w)) {
        io::WriteTextAtomically(stage.path() + "/recipe.yaml",
                                "# " + s->description + "\n" + worlds::RecipeYaml(w.world.recipe));
    }
    stage.Commit();
    w.dir = out;
}

py::array_t<double> TowerBases(const World& w) {
    py::array_t<double> out({w.world.towers.size(), std::size_t(3)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < w.world.towers.size(); ++i) {
        for (int a = 0; a < 3; ++a) m(i, a) = w.world.towers[i].base[a];
    }
    return out;
}

}  // namespace

void BindWorld(py::module_& m) {
    py::class_<World, std::shared_ptr<World>>(m, "World",
                                              "A procedural power-line corridor (world.yaml).")
        .def_property_readonly("name", [](const World& w) { return w.world.recipe.name; })
        .def_property_readonly("seed", [](const World& w) { return w.world.recipe.seed; })
        .def_property_readonly(
            "dir", [](const World& w) { return w.dir; },
            "the folder it was loaded from or saved to ('' if none)")
        .def_property_readonly("towers", &TowerBases, "tower base positions, N x 3 (ENU, m)")
        .def_property_readonly("wire_count", [](const World& w) { return w.world.wires.size(); })
        .def_property_readonly("summary", [](const World& w) { return worlds::Summary(w.world); })
        .def_property_readonly("recipe_yaml",
                               [](const World& w) { return worlds::RecipeYaml(w.world.recipe); })
        .def_property_readonly("description",
                               [](const World& w) {
                                   const auto* s = dynamic_cast<const SampledWorld*>(&w);
                                   return s ? s->description : std::string();
                               })
        .def(
            "chainage",
            [](const World& w, double x, double y) {
                return w.world.Chainage(Eigen::Vector2d(x, y));
            },
            py::arg("x"), py::arg("y"), "distance along the corridor from tower 0 [m]")
        .def("save", &Save, py::arg("out"), py::arg("force") = false,
             "writes world.yaml and world.ply into `out` (a sampled world also recipe.yaml)")
        .def("__repr__", [](const World& w) {
            return "<spanbench.World '" + w.world.recipe.name + "', " +
                   std::to_string(w.world.towers.size()) + " towers>";
        });
    m.def("generate_world", &Generate, py::arg("recipe") = "worlds/presets/default.yaml",
          py::arg("seed") = py::none(),
          "A world from a recipe file (spanbench world --config RECIPE [--seed N]).");
    m.def("load_world", &Load, py::arg("dir"), "A world folder written by spanbench world.");
    m.def("sample_world", &Sample, py::arg("index"), py::arg("seed") = 1,
          "Recipe `index` of the sampler's seed, generated (spanbench world --sample).");
}

}  // namespace spanbench::python
