// The Stanford diagram of integrity monitoring: per frame, the position error against the
// protection level the method stated, horizontal and vertical, with the alert limits and the
// error = level diagonal dividing the regions (normal, misleading, hazardously misleading,
// unavailable).
#pragma once

#include <string>
#include <vector>

namespace spanbench::plot {

struct StanfordSeries {
    std::string name;             ///< the method
    std::vector<double> error_m;  ///< per frame
    std::vector<double> level_m;  ///< its protection level (infinite: none stated)
};

struct StanfordInput {
    std::vector<StanfordSeries> horizontal, vertical;  ///< one series per method, same order
    double horizontal_alert_m = 1.0, vertical_alert_m = 1.0;
    int width_px = 1400;
    int height_px = 820;
};

/// Writes the two-panel PNG (log-log; frames without a level are counted in the key, not
/// drawn). Throws PlotError when gnuplot fails.
void StanfordPlot(const StanfordInput& input, const std::string& png_path);

}  // namespace spanbench::plot
