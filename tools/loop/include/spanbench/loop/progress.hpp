// Progress of a long step (a flight, a map, a grid), on stderr: a bar with the time left on a
// terminal, one line per tenth otherwise (a CI log, a file), so a long run is never silent.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace spanbench::loop {

/// Seconds on a monotonic clock.
using Clock = std::function<double()>;

/// `report(done, total)` for the step `what`: on a terminal (`terminal`) a bar redrawn in
/// place, else a line each time done/total passes a tenth once `quiet_s` have passed (a step
/// quicker than that stays silent: a refused input's error is then its only line); both with
/// the elapsed time and the time left at the rate so far.
std::function<void(int done, int total)> MakeProgress(const std::string& what, std::FILE* out,
                                                      bool terminal, Clock now = {},
                                                      double quiet_s = 5.0);

/// MakeProgress on stderr, a bar when stderr is a terminal.
std::function<void(int done, int total)> StderrProgress(const std::string& what);

}  // namespace spanbench::loop
