// A statistic as the CLI prints it: "-" when it is over no frame (never a 0 that reads as a
// perfect score), else the number in the given printf format.
#pragma once

#include <cstdio>
#include <string>

#include "spanbench/sim/scoring.hpp"

namespace spanbench::cli {

inline std::string StatText(const sim::ErrorStats& s, double value, const char* format = "%.3f") {
    if (s.count == 0) return "-";
    char buf[32];
    std::snprintf(buf, sizeof(buf), format, value);
    return buf;
}

}  // namespace spanbench::cli
