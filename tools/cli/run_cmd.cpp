// spanbench run --experiment YAML --out DIR, and spanbench demo [--out DIR] (the default one).
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "experiment.hpp"

namespace spanbench::cli {
namespace {

int RunAndSummarize(const std::string& experiment, const std::string& out) {
    const ExperimentResult r = RunExperiment(LoadExperimentConfigFile(experiment), out);
    for (const RunResult& run : r.runs) {
        std::printf("%s (%.0f km/h):\n", run.spec.name.c_str(), run.speed_kmh);
        for (const MethodResult& m : run.methods) {
            std::printf(
                "  %-8s ATE mean %7.3f m (tower %6.3f, span %7.3f)  ARE mean %6.3f deg  "
                "lost %d\n",
                m.name.c_str(), m.score.ate_all.mean, m.score.ate_tower.mean, m.score.ate_span.mean,
                m.score.are_all.mean, m.lost_frames);
        }
    }
    std::cout << "wrote " << out << "/report.json, " << out << "/report.md and per-run "
              << "estimates, errors.png, snapshot.png\n";
    return 0;
}

}  // namespace

int RunRun(int argc, char** argv) {
    const Args args(argc, argv, {"experiment", "out"}, {});
    if (args.help()) {
        std::cout << "usage: spanbench run --experiment configs/experiments/NAME.yaml --out DIR\n"
                     "World, mapping flight and prior map, then per run an inspection flight,\n"
                     "every method, scores, error plot and snapshot; DIR/report.json, report.md.\n";
        return 0;
    }
    return RunAndSummarize(args.Require("experiment"), args.Require("out"));
}

int RunDemo(int argc, char** argv) {
    const Args args(argc, argv, {"out"}, {});
    if (args.help()) {
        std::cout << "usage: spanbench demo [--out out/demo]\n"
                     "The default experiment (configs/experiments/default.yaml): see spanbench "
                     "run --help.\n";
        return 0;
    }
    return RunAndSummarize("configs/experiments/default.yaml", args.Get("out", "out/demo"));
}

}  // namespace spanbench::cli
