// Reading a report's numbers back for report.md (report_markdown.cpp, paper_markdown.cpp,
// report_distribution.cpp): NaN for null or absent, "-" where there is none.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace spanbench::loop {

/// A number of the report; NaN for null or absent.
inline double ReportNumber(const YAML::Node& n) {
    return n && n.IsScalar() ? std::strtod(n.Scalar().c_str(), nullptr) : std::nan("");
}

/// `x` printed with `format`, or "-" when it is not finite.
inline std::string NumberOrDash(double x, const char* format) {
    if (!std::isfinite(x)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof(buf), format, x);
    return buf;
}

}  // namespace spanbench::loop
