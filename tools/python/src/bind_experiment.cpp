// Experiments: `spanbench run` from Python, with the experiment's Python methods supplied to the
// closed loop as localizer factories.
#include <pybind11/stl.h>

#include "convert.hpp"
#include "objects.hpp"
#include "python_localizer.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/loop/experiment.hpp"

namespace spanbench::python {
namespace {

// The experiment's methods that are not built in: name, target, and where each is written.
std::vector<py::dict> ExternalMethods(const std::string& experiment, std::size_t max_points) {
    const loop::ExperimentConfig c = loop::LoadExperimentConfigFile(experiment, max_points);
    std::vector<py::dict> out;
    for (const loop::ExternalMethod& x : c.external) {
        py::dict d;
        d["name"] = x.name;
        d["target"] = x.target;
        d["file"] = x.file;
        d["line"] = x.line;
        out.push_back(d);
    }
    return out;
}

// As `spanbench run EXPERIMENT --out OUT`: built in a hidden sibling, renamed into place when
// complete. `classes` maps each external method's target to its Python class.
void Run(const std::string& experiment, const std::string& out, const py::dict& classes,
         bool record, std::optional<std::pair<int, int>> shard, bool force,
         std::size_t max_points) {
    Require(max_points >= 1, "max_points", "must be >= 1");
    loop::RunOptions options;
    if (shard) {
        Require(shard->second >= 1 && shard->first >= 1 && shard->first <= shard->second, "shard",
                "(K, N) with 1 <= K <= N");
        options.shard_index = shard->first;
        options.shard_count = shard->second;
    }
    options.record = record;
    options.final_out = out;
    const loop::ExperimentConfig config = loop::LoadExperimentConfigFile(experiment, max_points);
    for (const loop::ExternalMethod& x : config.external) {
        if (!classes.contains(x.target)) continue;  // refused by RunExperiment, naming the entry
        options.external_methods[x.target] =
            PythonFactory(py::reinterpret_borrow<py::object>(classes[py::str(x.target)]), x.name);
    }
    ClaimOut(out, force);
    io::StagedDir stage(out, "report.json");
    loop::RunExperiment(config, stage.path(), options);
    stage.Commit();
}

}  // namespace

void BindExperiment(py::module_& m) {
    m.def("_external_methods", &ExternalMethods, py::arg("experiment"),
          py::arg("max_points") = loop::kDefaultMaxGridPoints);
    m.def("_run_experiment", &Run, py::arg("experiment"), py::arg("out"), py::arg("classes"),
          py::arg("record") = false, py::arg("shard") = py::none(), py::arg("force") = false,
          py::arg("max_points") = loop::kDefaultMaxGridPoints);
}

}  // namespace spanbench::python
