#include "spanbench/plot/series_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "spanbench/plot/error_plot.hpp"
#include "spanbench/plot/gnuplot.hpp"

namespace spanbench::plot {

namespace {

std::string Trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> Split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(Trim(cell));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

std::size_t Column(const Table& t, const std::string& path, const std::string& name) {
    const auto it = std::find(t.columns.begin(), t.columns.end(), name);
    if (it == t.columns.end()) {
        std::string have;
        for (const auto& c : t.columns) have += (have.empty() ? "" : ", ") + c;
        throw InputError(path + ":1: " + name + ": no such column (have: " + have + ")");
    }
    return static_cast<std::size_t>(it - t.columns.begin());
}

}  // namespace

Table ReadCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open");
    Table t;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (Trim(line).empty() || Trim(line)[0] == '#') continue;
        const std::vector<std::string> cells = Split(line);
        if (t.columns.empty()) {
            t.columns = cells;
            continue;
        }
        if (cells.size() != t.columns.size()) {
            throw InputError(path + ":" + std::to_string(n) + ": expected " +
                             std::to_string(t.columns.size()) + " values, got " +
                             std::to_string(cells.size()));
        }
        std::vector<double> row;
        for (std::size_t c = 0; c < cells.size(); ++c) {
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end != '\0') {
                throw InputError(path + ":" + std::to_string(n) + ": " + t.columns[c] +
                                 ": not a number: '" + cells[c] + "'");
            }
            row.push_back(v);
        }
        t.rows.push_back(std::move(row));
    }
    if (t.columns.empty()) throw InputError(path + ":1: empty file (expected a header row)");
    return t;
}

void SeriesPlot(const std::string& csv_path, const std::string& x_col,
                const std::vector<std::string>& y_cols, const std::string& png_path,
                const SeriesOptions& options) {
    const Table t = ReadCsv(csv_path);
    if (y_cols.empty()) throw InputError(csv_path + ": no y column asked for");
    if (t.rows.empty()) throw InputError(csv_path + ": no data rows");
    const std::size_t xi = Column(t, csv_path, x_col);
    std::vector<std::size_t> yi;
    for (const auto& y : y_cols) yi.push_back(Column(t, csv_path, y));

    std::ostringstream data;
    char buf[64];
    for (const auto& row : t.rows) {
        std::snprintf(buf, sizeof(buf), "%.12g", row[xi]);
        data << buf;
        for (std::size_t c : yi) {
            std::snprintf(buf, sizeof(buf), " %.12g", row[c]);
            data << buf;
        }
        data << "\n";
    }
    std::ostringstream gp;
    gp << PngTerminal(options.width_px, options.height_px) << "set output \"out.png\"\n";
    if (!options.title.empty()) gp << "set title " << Quote(options.title) << "\n";
    gp << "set grid back linetype 1 linewidth 1 linecolor rgb \"#d4d4d4\"\n"
       << "set key top left Left reverse opaque box linecolor rgb \"#a0a0a0\"\n"
       << "set xlabel " << Quote(options.x_label.empty() ? x_col : options.x_label) << "\n";
    if (!options.y_label.empty()) gp << "set ylabel " << Quote(options.y_label) << "\n";
    // A little room around the data so end points are not cut by the border.
    gp << "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.02\n";
    if (options.log_x) gp << "set logscale x\n";
    if (options.log_y) gp << "set logscale y\n";
    gp << "plot ";
    for (std::size_t i = 0; i < yi.size(); ++i) {
        if (i) gp << ", \\\n     ";
        gp << "\"series.dat\" using 1:" << i + 2 << " with linespoints linewidth 2 pointtype 7 "
           << "pointsize 1.2 linecolor rgb " << Quote(EstimateColor(i)) << " title "
           << Quote(y_cols[i]);
    }
    gp << "\n";
    RunGnuplot(gp.str(), {{"series.dat", data.str()}}, png_path);
}

}  // namespace spanbench::plot
