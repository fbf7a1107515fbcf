// The distribution of every method's scores over a grid's points in report.md: ATE, along-span
// rms over the bound and lost frames (median, 90th and 95th percentile, worst), the map
// recall's low end, and the worst points named with where each method lost track.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace spanbench::loop {

struct Quantiles {
    int count = 0;  ///< finite values
    double median = NAN, p90 = NAN, p95 = NAN, worst = NAN;
};
/// Over the finite values, linear between order statistics; NaN without any.
Quantiles QuantilesOf(std::vector<double> values);

/// The section, for grids of at least 4 points (nothing below). `runs` are the report's run
/// entries, `map_recall` each map's separation recall.
void DistributionTable(std::ostringstream& o, const std::vector<YAML::Node>& runs,
                       const std::vector<double>& map_recall);

}  // namespace spanbench::loop
