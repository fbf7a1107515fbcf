// The spanbench subcommands. Each takes the arguments after its name and returns the exit code;
// bad input throws config::ConfigError or cli::UsageError (exit 2), an output that cannot be
// written io::WriteError (exit 3); anything else is a bug (exit 1).
#pragma once

namespace spanbench::cli {

int RunWorld(int argc, char** argv);
int RunDemo(int argc, char** argv);
int RunRun(int argc, char** argv);
int RunMerge(int argc, char** argv);
int RunClean(int argc, char** argv);
int RunFly(int argc, char** argv);
int RunBench(int argc, char** argv);
int RunBenchSim(int argc, char** argv);
int RunScore(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunPlot(int argc, char** argv);
int RunBenchRender(int argc, char** argv);
int RunMap(int argc, char** argv);
int RunLocalize(int argc, char** argv);
int RunExport(int argc, char** argv);
int RunBound(int argc, char** argv);
int RunBenchLocalizer(int argc, char** argv);

}  // namespace spanbench::cli
