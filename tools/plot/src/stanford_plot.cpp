#include "spanbench/plot/stanford_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "spanbench/plot/error_plot.hpp"
#include "spanbench/plot/gnuplot.hpp"

namespace spanbench::plot {
namespace {

constexpr double kFloor = 1e-3;  // [m]: errors and levels below it are drawn on it

std::string Data(const StanfordSeries& s, int* without_level) {
    std::ostringstream out;
    char line[64];
    *without_level = 0;
    for (std::size_t k = 0; k < s.error_m.size() && k < s.level_m.size(); ++k) {
        if (!std::isfinite(s.level_m[k])) {
            ++*without_level;
            continue;
        }
        std::snprintf(line, sizeof(line), "%.6g %.6g\n", std::max(kFloor, s.error_m[k]),
                      std::max(kFloor, s.level_m[k]));
        out << line;
    }
    return out.str();
}

double Largest(const std::vector<StanfordSeries>& series, double alert_m) {
    double top = 10.0 * alert_m;
    for (const StanfordSeries& s : series) {
        for (double e : s.error_m) top = std::max(top, e);
        for (double l : s.level_m) top = std::isfinite(l) ? std::max(top, l) : top;
    }
    return std::pow(10.0, std::ceil(std::log10(top)));
}

std::string Panel(const std::vector<StanfordSeries>& series, double alert_m, const char* axis,
                  const std::string& prefix, std::map<std::string, std::string>& files) {
    const double top = Largest(series, alert_m);
    std::ostringstream gp;
    gp << "set title \"" << axis << "\"\n"
       << "set xrange [" << kFloor << ":" << top << "]\nset yrange [" << kFloor << ":" << top
       << "]\n"
       << "set xlabel \"" << axis << " position error [m]\"\n"
       << "set ylabel \"" << axis << " protection level [m]\"\n"
       << "set arrow 1 from " << alert_m << "," << kFloor << " to " << alert_m << "," << top
       << " nohead dashtype 2 linecolor rgb \"#404040\"\n"
       << "set arrow 2 from " << kFloor << "," << alert_m << " to " << top << "," << alert_m
       << " nohead dashtype 2 linecolor rgb \"#404040\"\n"
       << "set label 1 \"alert limit\" at " << alert_m * 1.1 << "," << kFloor * 2
       << " textcolor rgb \"#404040\"\n"
       << "set label 2 \"normal\" at " << kFloor * 2 << "," << alert_m * 0.5
       << " textcolor rgb \"#707070\"\n"
       << "set label 3 \"misleading\" at " << alert_m * 0.3 << "," << kFloor * 2
       << " right textcolor rgb \"#707070\"\n"
       << "set label 4 \"hazardously misleading\" at " << alert_m * 1.5 << "," << alert_m * 0.3
       << " textcolor rgb \"#b00000\"\n"
       << "set label 5 \"unavailable\" at " << kFloor * 2 << "," << alert_m * 3
       << " textcolor rgb \"#707070\"\n";
    std::string cmd =
        "plot x with lines dashtype 3 linecolor rgb \"#808080\" title \"error = level\"";
    for (std::size_t i = 0; i < series.size(); ++i) {
        int without = 0;
        const std::string name = prefix + std::to_string(i) + ".dat";
        files[name] = Data(series[i], &without);
        std::string title = series[i].name;
        if (without > 0) title += " (" + std::to_string(without) + " frames without a level)";
        if (files[name].empty()) {
            cmd += ", NaN with points pointtype 7 linecolor rgb " + Quote(EstimateColor(i)) +
                   " title " + Quote(title);
            continue;
        }
        cmd += ", \\\n     " + Quote(name) + " using 1:2 with points pointtype 7 pointsize 0.4 " +
               "linecolor rgb " + Quote(EstimateColor(i)) + " title " + Quote(title);
    }
    return gp.str() + cmd + "\n";
}

}  // namespace

void StanfordPlot(const StanfordInput& in, const std::string& png_path) {
    std::map<std::string, std::string> files;
    std::ostringstream gp;
    gp << PngTerminal(in.width_px, in.height_px) << "set output \"out.png\"\n"
       << "set multiplot layout 1,2\n"
       << "set logscale xy\nset format x \"%g\"\nset format y \"%g\"\n"
       << "set grid back linetype 1 linewidth 1 linecolor rgb \"#d4d4d4\"\n"
       << "set key below box\nset border linewidth 1.2\nset size ratio -1\n"
       << Panel(in.horizontal, in.horizontal_alert_m, "horizontal", "h", files)
       << "unset arrow\nunset label\n"
       << Panel(in.vertical, in.vertical_alert_m, "vertical", "v", files) << "unset multiplot\n";
    RunGnuplot(gp.str(), files, png_path);
}

}  // namespace spanbench::plot
