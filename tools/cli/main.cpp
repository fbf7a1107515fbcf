// spanbench: one executable, one subcommand per verb of DESIGN.md's command line.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/plot/gnuplot.hpp"
#include "spanbench/worlds/generator.hpp"

namespace {

struct Command {
    const char* name;
    int (*run)(int, char**);
    const char* help;
};

const Command kCommands[] = {
    {"world", spanbench::cli::RunWorld, "generate a procedural world (towers, spans, terrain)"},
    {"demo", spanbench::cli::RunDemo, "run the default closed-loop experiment"},
    {"run", spanbench::cli::RunRun, "run a closed-loop experiment (configs/experiments/*.yaml)"},
    {"merge", spanbench::cli::RunMerge, "merge the partial reports of sharded runs (run --shard)"},
    {"fly", spanbench::cli::RunFly, "record a simulated flight (VLP-16 scans, IMU, ground truth)"},
    {"map", spanbench::cli::RunMap, "build the prior map (tower cloud + parametric wires)"},
    {"localize", spanbench::cli::RunLocalize,
     "run a localizer over a recorded flight or a ROS bag"},
    {"export", spanbench::cli::RunExport, "a recorded flight as a ROS bag or a KITTI folder"},
    {"bound", spanbench::cli::RunBound,
     "physical limit of a flight (posterior Cramer-Rao bound along, lateral, vertical)"},
    {"bench", spanbench::cli::RunBench, "throughput figures side by side (bench sim|localizer)"},
    {"score", spanbench::cli::RunScore, "score estimates against a flight's ground truth"},
    {"render", spanbench::cli::RunRender,
     "headless snapshot of a world, scan and trajectories (PNG)"},
    {"plot", spanbench::cli::RunPlot,
     "error-vs-distance curves of estimates, or x/y series from CSV"},
};

void PrintUsage() {
    std::fprintf(stderr, "usage: spanbench <command> [options]   (spanbench <command> --help)\n\n");
    for (const Command& c : kCommands) std::fprintf(stderr, "  %-10s %s\n", c.name, c.help);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        PrintUsage();
        return argc < 2 ? 2 : 0;
    }
    for (const Command& c : kCommands) {
        if (std::string(argv[1]) != c.name) continue;
        try {
            return c.run(argc - 2, argv + 2);
        } catch (const spanbench::config::ConfigError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::cli::UsageError& e) {
            std::fprintf(stderr, "spanbench %s: usage error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::loop::InputError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::plot::InputError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::worlds::GenerationError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::io::DataError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 2;
        } catch (const spanbench::io::WriteError& e) {
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 1;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "spanbench %s: internal error: %s\n", c.name, e.what());
            return 1;
        }
    }
    std::fprintf(stderr, "spanbench: unknown command '%s'\n\n", argv[1]);
    PrintUsage();
    return 2;
}
