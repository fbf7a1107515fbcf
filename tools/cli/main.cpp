// spanbench: one executable, one subcommand per verb of docs/design.md's command line.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/common/data_path.hpp"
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
    {"demo", spanbench::cli::RunDemo,
     "run the default closed-loop experiment (a re-run replaces the earlier demo)"},
    {"run", spanbench::cli::RunRun, "run a closed-loop experiment (configs/experiments/*.yaml)"},
    {"merge", spanbench::cli::RunMerge, "merge the partial reports of sharded runs (run --shard)"},
    {"clean", spanbench::cli::RunClean,
     "remove the stages interrupted runs left (.NAME.partial-PID)"},
    {"fly", spanbench::cli::RunFly, "record a simulated flight (VLP-16 scans, IMU, ground truth)"},
    {"map", spanbench::cli::RunMap, "build the prior map (tower cloud + parametric wires)"},
    {"localize", spanbench::cli::RunLocalize,
     "run a localizer over a recorded flight or a ROS bag"},
    {"export", spanbench::cli::RunExport, "a recorded flight as a ROS bag or a KITTI folder"},
    {"bound", spanbench::cli::RunBound,
     "approximate posterior Cramer-Rao bound of a flight (along, lateral, vertical)"},
    {"bench", spanbench::cli::RunBench, "throughput figures side by side (bench sim|localizer)"},
    {"score", spanbench::cli::RunScore, "score estimates against a flight's ground truth"},
    {"render", spanbench::cli::RunRender,
     "headless snapshot of a world, scan and trajectories (PNG)"},
    {"plot", spanbench::cli::RunPlot,
     "error-vs-distance curves of estimates, or x/y series from CSV"},
};

// The exit-code contract every verb keeps (docs/design.md, "Exit codes").
constexpr const char* kExitCodes =
    "\nexit codes:\n"
    "  0  done\n"
    "  2  bad input: a config, data file or option, named with file, line and key (or the\n"
    "     option); also an --out that would replace an input, one that exists without\n"
    "     --force, or one that is not an earlier output of that verb\n"
    "  3  an output or I/O failure, naming the path: a full disk, no permission, an --out\n"
    "     that is a device, FIFO or symbolic link; or a tool the output needs is missing\n"
    "     (gnuplot, a headless OpenGL)\n"
    "  1  a bug (\"internal error\"): please report it with the command line\n";

void PrintUsage(std::FILE* to) {
    std::fprintf(to, "usage: spanbench <command> [options]   (spanbench <command> --help)\n");
    std::fprintf(to, "       spanbench --version\n\n");
    for (const Command& c : kCommands) std::fprintf(to, "  %-10s %s\n", c.name, c.help);
    std::fputs(kExitCodes, to);
}

// Where the shipped configs and world presets are when not in the working folder: the share
// folder beside an installed binary (<prefix>/bin/../share/spanbench), or the source tree for the
// binary of a build tree; SPANBENCH_DATA (a folder) comes first.
void SetDataRoots() {
    namespace fs = std::filesystem;
    auto& roots = spanbench::config::DataRoots();
    if (const char* env = std::getenv("SPANBENCH_DATA"); env != nullptr && *env != '\0') {
        roots.push_back(env);
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return;
    const fs::path share = exe.parent_path().parent_path() / "share" / "spanbench";
    if (fs::is_directory(share / "configs", ec)) roots.push_back(share.string());
    // /proc/self/exe has its symbolic links resolved: compare with the build tree's real path.
    const std::string build_tree = fs::weakly_canonical(SPANBENCH_BINARY_DIR, ec).string();
    if (!ec && exe.string().rfind(build_tree + "/", 0) == 0) roots.push_back(SPANBENCH_SOURCE_DIR);
}

}  // namespace

int main(int argc, char** argv) {
    SetDataRoots();
    if (argc == 2 && !std::strcmp(argv[1], "--version")) {
        std::printf("spanbench %s\n", SPANBENCH_VERSION);
        return 0;
    }
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        PrintUsage(argc < 2 ? stderr : stdout);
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
            return 3;
        } catch (const std::filesystem::filesystem_error& e) {  // an I/O failure on a path
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 3;
        } catch (const spanbench::plot::PlotError& e) {  // gnuplot missing or failing
            std::fprintf(stderr, "spanbench %s: error: %s\n", c.name, e.what());
            return 3;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "spanbench %s: internal error (a bug, please report it): %s\n",
                         c.name, e.what());
            return 1;
        }
    }
    std::fprintf(stderr, "spanbench: unknown command '%s'\n\n", argv[1]);
    PrintUsage(stderr);
    return 2;
}
