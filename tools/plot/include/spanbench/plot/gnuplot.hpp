// Runs gnuplot on a script and its data files in a private temporary directory, and moves the
// resulting image to its destination atomically.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace spanbench::plot {

/// Bad or missing input (file:line: what); the CLI maps it to exit code 2.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// gnuplot is missing or failed; what() carries its stderr.
class PlotError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Writes `files` (name → content) and `script` into a fresh temporary directory, runs
/// `gnuplot script` there (the script must `set output "out.png"`), then moves out.png to
/// `png_path`. The temporary directory is removed in every case.
void RunGnuplot(const std::string& script, const std::map<std::string, std::string>& files,
                const std::string& png_path);

/// A string literal for a gnuplot script: double-quoted, with \ and " escaped.
std::string Quote(const std::string& text);

/// The terminal line: pngcairo when gnuplot has it, else the libgd png terminal.
std::string PngTerminal(int width_px, int height_px);

}  // namespace spanbench::plot
