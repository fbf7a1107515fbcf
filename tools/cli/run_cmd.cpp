// spanbench run [--experiment] YAML --out DIR [--shard K/N], and spanbench demo [--out DIR]
// (the default experiment).
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "output_claim.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/report.hpp"
#include "stat_text.hpp"

namespace spanbench::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDemoExperiment = "configs/experiments/default.yaml";

// Whether `dir` holds an earlier demo: a report of the default experiment, whose report.json
// starts with its schema and name (loop/report.cpp writes them first).
bool IsDemoOutput(const std::string& dir) {
    if (!IsOutputOf(dir, kReportOutput)) return false;
    std::ifstream in(dir + "/report.json", std::ios::binary);
    std::string head(128, '\0');
    in.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head.rfind("{\"schema\": \"spanbench.report/1\", \"name\": \"default\",", 0) == 0;
}

// --shard K/N: integers with 1 <= K <= N.
void ParseShard(const std::string& v, loop::RunOptions* o) {
    const auto slash = v.find('/');
    try {
        std::size_t a = 0, b = 0;
        const std::string k = v.substr(0, slash), n = v.substr(slash + 1);
        if (slash != std::string::npos && !k.empty() && !n.empty()) {
            o->shard_index = std::stoi(k, &a);
            o->shard_count = std::stoi(n, &b);
            if (a == k.size() && b == n.size() && o->shard_count >= 1 && o->shard_index >= 1 &&
                o->shard_index <= o->shard_count) {
                return;
            }
        }
    } catch (const std::exception&) {
    }
    throw UsageError("option --shard expects K/N with 1 <= K <= N, got '" + v + "'");
}

#ifdef SPANBENCH_PYTHON_EXECUTABLE
// An experiment naming python:module.Class methods runs through the Python module, which
// imports them (spanbench.run_experiment, docs/python.md): this process becomes Debian's
// interpreter with the module found beside this executable (the build tree's python/, or the
// install's), and its exit code is the run's (2: bad input, the message naming file and line).
constexpr const char* kThroughPython = R"py(import sys
experiment, out, record, shard, force, threads, max_points = sys.argv[1:]
try:
    import spanbench
except ImportError as e:
    print(f"{experiment}: methods: python: methods need the Python module spanbench ({e})",
          file=sys.stderr)
    sys.exit(2)
if int(threads) > 0:
    spanbench.set_threads(int(threads))
try:
    spanbench.run_experiment(experiment, out, record=record == "1", force=force == "1",
                             shard=tuple(map(int, shard.split("/"))) if shard else None,
                             max_points=int(max_points))
except ValueError as e:
    print(e, file=sys.stderr)
    sys.exit(2)
print(f"wrote {out}/report.json, {out}/report.md and per-run estimates (python: methods "
      "through the Python module)")
)py";

[[noreturn]] void RunThroughPython(const Args& args, const std::string& experiment,
                                   const std::string& out) {
    const fs::path bin = fs::canonical("/proc/self/exe").parent_path();
    std::string path = (bin.parent_path() / "python").string() + ":" +
                       (bin.parent_path() / SPANBENCH_PYTHON_INSTALL_DIR).string();
    if (const char* old = std::getenv("PYTHONPATH")) path += std::string(":") + old;
    ::setenv("PYTHONPATH", path.c_str(), 1);
    const std::vector<std::string> argv_s = {
        SPANBENCH_PYTHON_EXECUTABLE,
        "-c",
        kThroughPython,
        experiment,
        out,
        args.Has("record") ? "1" : "0",
        args.Get("shard", ""),
        args.Has("force") ? "1" : "0",
        args.Get("threads", "0"),
        args.Get("max-points", std::to_string(loop::kDefaultMaxGridPoints))};
    std::vector<char*> argv;
    for (const std::string& a : argv_s) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::fflush(nullptr);
    ::execv(SPANBENCH_PYTHON_EXECUTABLE, argv.data());
    throw std::runtime_error(std::string("cannot start ") + SPANBENCH_PYTHON_EXECUTABLE + ": " +
                             std::strerror(errno));
}
#endif

int RunAndSummarize(const Args& args, const std::string& experiment, const std::string& out) {
    loop::RunOptions options;
    if (args.Has("shard")) ParseShard(args.Get("shard", ""), &options);
    const ThreadLimit threads(args);
    options.record = args.Has("record");
    options.threads = threads.threads();
    options.progress = true;
    options.final_out = out;
    const std::size_t max_points = static_cast<std::size_t>(
        args.GetInt("max-points", static_cast<int>(loop::kDefaultMaxGridPoints), 1, 100000000));
    const loop::ExperimentConfig config = loop::LoadExperimentConfigFile(experiment, max_points);
#ifdef SPANBENCH_PYTHON_EXECUTABLE
    if (!config.external.empty()) RunThroughPython(args, experiment, out);
#endif
    loop::CheckExternalMethods(config, options);  // without the module: refused, exit 2
    std::fprintf(stderr, "[run] %s: %zu grid points%s\n", experiment.c_str(), config.points.size(),
                 options.shard_count ? " (all shards)" : "");
    // Built in a hidden sibling and renamed into place when complete: a failed or interrupted
    // re-run leaves a finished experiment as it was.
    io::StagedDir stage(out, "report.json");
    const loop::ExperimentResult r = loop::RunExperiment(config, stage.path(), options);
    stage.Commit();
    for (const loop::RunResult& run : r.runs) {
        std::printf("%s (%.0f km/h):\n", run.point.name.c_str(), run.speed_kmh);
        for (const loop::MethodResult& m : run.methods) {
            const sim::Score& s = m.score;
            std::printf("  %-8s ATE mean %7s m (tower %6s, span %7s)  ARE mean %6s deg  lost %d\n",
                        m.name.c_str(), StatText(s.ate_all, s.ate_all.mean).c_str(),
                        StatText(s.ate_tower, s.ate_tower.mean).c_str(),
                        StatText(s.ate_span, s.ate_span.mean).c_str(),
                        StatText(s.are_all, s.are_all.mean).c_str(), m.lost_frames);
        }
    }
    std::cout << "wrote " << out << "/report.json" << (options.shard_count ? " (partial)" : "")
              << ", " << out << "/report.md and per-run "
              << "estimates, errors.png, snapshot.png" << (options.record ? ", flights" : "")
              << "\n";
    return 0;
}

}  // namespace

int RunRun(int argc, char** argv) {
    const Args args(argc, argv, {"experiment", "out", "threads", "shard", "max-points"},
                    {"record", "force"}, 1);
    if (args.help()) {
        std::cout << "usage: spanbench run [--experiment] configs/experiments/NAME.yaml --out DIR\n"
                     "         [--record] [--threads N] [--shard K/N] [--max-points N] [--force]\n"
                     "Per grid point (runs x grid, loop/grid.hpp) an inspection flight over the\n"
                     "point's world and prior map (each built once), every method frame by frame\n"
                     "in memory, scores, error plot and snapshot; DIR/report.json, report.md, per\n"
                     "run groundtruth.tum, estimate_*.tum, timing.csv and run.json. --record also\n"
                     "writes every flight's scans (MAP/mapping_flight, RUN/flight). --shard K/N\n"
                     "runs grid points K, K+N, ... into a partial report for spanbench merge.\n"
                     "A grid of more than --max-points points (default 100000) is refused\n"
                     "before anything runs. An experiment naming python:module.Class methods\n"
                     "runs through the Python module (spanbench.run_experiment).\n"
                  << kForceHelp;
        return 0;
    }
    if (args.positional().size() > 1 || (args.Has("experiment") && !args.positional().empty())) {
        throw UsageError("one experiment: --experiment YAML or YAML");
    }
    const std::string experiment =
        args.positional().empty() ? args.Require("experiment") : args.positional().front();
    RefuseOutputOverInputs(args, "out", {"experiment", ""});
    ClaimOutput(args, "out", kReportOutput);
    return RunAndSummarize(args, experiment, args.Require("out"));
}

int RunDemo(int argc, char** argv) {
    const Args args(argc, argv, {"out", "threads"}, {"record", "force"});
    if (args.help()) {
        std::cout << "usage: spanbench demo [--out out/demo] [--record] [--threads N] [--force]\n"
                     "The default experiment (configs/experiments/default.yaml): see spanbench "
                     "run --help.\n"
                     "A re-run replaces the earlier demo at --out (a report of the default\n"
                     "experiment) without --force; any other existing --out is refused as by\n"
                     "spanbench run (--force: an earlier report of another experiment too).\n";
        return 0;
    }
    const std::string out = args.Get("out", "out/demo");
    ClaimOutputPath(out, kReportOutput, args.Has("force") || IsDemoOutput(out));
    return RunAndSummarize(args, kDemoExperiment, out);
}

int RunMerge(int argc, char** argv) {
    const Args args(argc, argv, {"out"}, {"force"}, SIZE_MAX);
    if (args.help()) {
        std::cout << "usage: spanbench merge SHARD_DIR... --out DIR [--force]\n"
                     "Merges the partial reports of spanbench run --shard K/N into the report\n"
                     "the unsharded run writes (same scores); copies every run folder, world\n"
                     "and map into DIR, built in a hidden sibling and renamed into place when\n"
                     "complete. Refuses shards of different experiments, overlapping or\n"
                     "missing grid points, run folders without their estimates, a world or map\n"
                     "folder outside its shard, and a DIR that is not a report (exit 2).\n"
                  << kForceHelp;
        return 0;
    }
    if (args.positional().empty()) throw UsageError("merge needs the shards' directories");
    const std::string out = args.Require("out");
    RefuseOutputOverInputs(args, "out", {""});
    ClaimOutput(args, "out", kReportOutput);
    loop::MergeReports(args.positional(), out);
    std::cout << "merged " << args.positional().size() << " shards into " << out << "/report.json, "
              << out << "/report.md\n";
    return 0;
}

}  // namespace spanbench::cli
