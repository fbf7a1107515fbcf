// A general x/y plot from a CSV file with a header row (sweeps: error against speed, against
// missing-wire fraction, ...).
#pragma once

#include <string>
#include <vector>

namespace spanbench::plot {

struct SeriesOptions {
    std::string title;
    std::string x_label;  ///< "" = the x column's name
    std::string y_label;  ///< "" = none
    bool log_x = false;
    bool log_y = false;
    int width_px = 1000;
    int height_px = 650;
};

/// Columns of a CSV with a header row; numbers only below it. Throws InputError naming
/// file:line: column for a missing file, column or a non-number.
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};
Table ReadCsv(const std::string& path);

/// One line-and-points curve per y column against x_col. Throws InputError or PlotError.
void SeriesPlot(const std::string& csv_path, const std::string& x_col,
                const std::vector<std::string>& y_cols, const std::string& png_path,
                const SeriesOptions& options = {});

}  // namespace spanbench::plot
