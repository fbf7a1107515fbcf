// spanbench bench sim|localizer: throughput figures side by side. Each room adds its target.
#include <cstring>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"

namespace spanbench::cli {

int RunBench(int argc, char** argv) {
    struct Target {
        const char* name;
        int (*run)(int, char**);
    };
    static const Target kTargets[] = {
        {"sim", RunBenchSim},
        {"render", RunBenchRender},
        {"localizer", RunBenchLocalizer},
    };
    if (argc < 1 || !std::strcmp(argv[0], "--help") || !std::strcmp(argv[0], "-h")) {
        std::cout << "usage: spanbench bench <target> [options]   targets:";
        for (const Target& t : kTargets) std::cout << " " << t.name;
        std::cout << "\n";
        return argc < 1 ? 2 : 0;
    }
    for (const Target& t : kTargets) {
        if (!std::strcmp(argv[0], t.name)) return t.run(argc - 1, argv + 1);
    }
    throw UsageError(std::string("unknown bench target '") + argv[0] + "'");
}

}  // namespace spanbench::cli
