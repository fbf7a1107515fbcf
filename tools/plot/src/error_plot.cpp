#include "spanbench/plot/error_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "spanbench/plot/gnuplot.hpp"

namespace spanbench::plot {

namespace {

// The log axes' floor [m, deg]: errors from a millimetre to kilometres share one figure, so
// the best method is no flat line on zero beside one that diverged.
constexpr double kFloor = 1e-3;

std::string DataFile(const ErrorSeries& s) {
    std::ostringstream out;
    out << "# distance_m translation_m rotation_deg\n";
    char line[96];
    for (std::size_t i = 0; i < s.distance_m.size(); ++i) {
        // On the log axis an exact frame sits on the floor.
        std::snprintf(line, sizeof(line), "%.6f %.9g %.9g\n", s.distance_m[i],
                      std::max(kFloor, s.translation_m[i]), std::max(kFloor, s.rotation_deg[i]));
        out << line;
    }
    return out.str();
}

std::string ZoneObjects(const std::vector<Interval>& zones) {
    std::ostringstream out;
    int id = 1;
    for (const Interval& z : zones) {
        const double lo = z.begin_m, hi = z.end_m > z.begin_m ? z.end_m : z.begin_m + 1e-3;
        out << "set object " << id << " rect from " << lo << ", graph 0 to " << hi
            << ", graph 1 fillcolor rgb \"#e4e4e4\" fillstyle solid 1.0 noborder behind\n";
        out << "set label " << id++ << " " << Quote(z.label) << " at " << 0.5 * (lo + hi)
            << ", graph 0.93 center textcolor rgb \"#707070\" front\n";
    }
    return out.str();
}

std::string PlotCommand(const std::vector<ErrorSeries>& series, int column) {
    std::string cmd = "plot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
        if (i) cmd += ", \\\n     ";
        cmd += Quote("est" + std::to_string(i) + ".dat") + " using 1:" + std::to_string(column) +
               " with lines linewidth 2 linecolor rgb " + Quote(EstimateColor(i)) + " title " +
               Quote(series[i].name);
    }
    return cmd + "\n";
}

}  // namespace

// Matching the renderer's trajectory colours (render/colors.cpp).
const char* EstimateColor(std::size_t i) {
    static const char* kColors[] = {"#c800a0", "#0096dc", "#dc1e1e", "#00823c",
                                    "#965a00", "#6e3cc8", "#e68c00"};
    return kColors[i % 7];
}

ErrorPlotResult ErrorPlot(const PlotInput& input, const std::string& png_path) {
    if (input.groundtruth.empty()) throw InputError("the ground truth has no poses");
    ErrorPlotResult result;
    std::vector<ErrorSeries> drawn;
    for (const Estimate& e : input.estimates) {
        ErrorSeries s = ComputeErrors(input.groundtruth, e, input.match_tolerance_s);
        result.series.push_back(s);
        if (s.distance_m.empty()) {
            result.skipped.push_back(e.name);
        } else {
            drawn.push_back(std::move(s));
        }
    }
    if (drawn.empty()) {
        throw InputError("no estimate pose matches a ground-truth timestamp (within " +
                         std::to_string(input.match_tolerance_s) + " s)");
    }
    std::map<std::string, std::string> files;
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        files["est" + std::to_string(i) + ".dat"] = DataFile(drawn[i]);
    }
    const double length = DistanceAlong(input.groundtruth).back();
    std::ostringstream gp;
    gp << PngTerminal(input.width_px, input.height_px) << "set output \"out.png\"\n"
       << "set multiplot layout 2,1" << (input.title.empty() ? "" : " title " + Quote(input.title))
       << "\n"
       << "set grid back linetype 1 linewidth 1 linecolor rgb \"#d4d4d4\"\n"
       << "set key tmargin center horizontal Left reverse samplen 3 width 2\n"
       << "set border linewidth 1.2\n"
       << "set xrange [0:" << (length > 0 ? length : 1.0) << "]\n"
       << "set logscale y\nset format y \"%g\"\n"
       << "set yrange [" << kFloor << ":1<*]\n"
       << "set lmargin 12\n"
       << ZoneObjects(input.tower_zones) << "set ylabel \"translation error [m]\"\n"
       << "set format x \"\"\n"
       << PlotCommand(drawn, 2) << "set format x \"%g\"\n"
       << "set xlabel \"distance along the flight [m]   (shaded: tower zones)\"\n"
       << "set ylabel \"rotation error [deg]\"\n"
       << "unset key\n"
       << PlotCommand(drawn, 3) << "unset multiplot\n";
    RunGnuplot(gp.str(), files, png_path);
    return result;
}

}  // namespace spanbench::plot
