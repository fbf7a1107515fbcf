// spanbench plot: error curves of estimates against a flight's ground truth, or x/y series from
// a CSV (sweeps). Both are library calls (spanbench/plot/*.hpp); this is the command-line face.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "spanbench/loop/world_scan.hpp"
#include "spanbench/plot/error_plot.hpp"
#include "spanbench/plot/gnuplot.hpp"
#include "spanbench/plot/series_plot.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {

namespace {

const char* kHelp =
    R"(usage: spanbench plot (--flight DIR | --groundtruth FILE.tum) --estimate FILE.tum...
                      [--world DIR] --out errors.png
       spanbench plot --csv FILE --x COLUMN --y COLUMN[,COLUMN...] --out series.png
  error curves: translation and rotation error against distance along the flight, one curve
  per estimate (estimate_<method>.tum names it), tower zones shaded when the world is known
  (--world, or the flight's own world). Every frame of an estimate is drawn, a start hold's
  too, as in a run's errors.png (the run's report leaves the hold out of its scores).
  --flight DIR          flight recording (its groundtruth.tum and world)
  --groundtruth FILE    ground truth as TUM instead of a flight
  --estimate FILE.tum   repeatable
  --world DIR           world for the tower zones
  --tolerance-s S       timestamp matching tolerance [0.001]
  series: --csv FILE --x COL --y COL,COL [--xlabel T] [--ylabel T] [--logx] [--logy]
  both:   --title TEXT --width W --height H --out FILE.png
          --force: replace an earlier PNG at --out (any other existing file is refused)
)";

std::vector<std::string> SplitCommas(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
        const std::size_t comma = s.find(',', start);
        const std::string item =
            s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!item.empty()) out.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::vector<io::StampedPose> ReadTumInput(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw plot::InputError(path + ": no such file");
    try {
        return io::ReadTum(path);
    } catch (const std::runtime_error& e) {
        throw plot::InputError(e.what());
    }
}

int Series(const Args& args) {
    plot::SeriesOptions o;
    o.title = args.Get("title", "");
    o.x_label = args.Get("xlabel", "");
    o.y_label = args.Get("ylabel", "");
    o.log_x = args.Has("logx");
    o.log_y = args.Has("logy");
    o.width_px = args.GetInt("width", o.width_px, 16, 8192);
    o.height_px = args.GetInt("height", o.height_px, 16, 8192);
    const std::string out = args.Require("out");
    plot::SeriesPlot(args.Require("csv"), args.Require("x"), SplitCommas(args.Require("y")), out,
                     o);
    std::fprintf(stderr, "spanbench plot: wrote %s\n", out.c_str());
    return 0;
}

int Errors(const Args& args) {
    plot::PlotInput in;
    const std::string out = args.Require("out");
    std::string world_dir = args.Get("world", "");
    std::unique_ptr<sim::FlightReader> reader;
    if (args.Has("flight")) {
        const std::string dir = args.Get("flight", "");
        if (!std::filesystem::is_directory(dir))
            throw plot::InputError(dir + ": no such directory");
        reader = OpenRecordedFlight(dir);
        const sim::FlightReader& flight = *reader;
        in.groundtruth = flight.groundtruth();
        // The flight's own world gives the zones when it is still where the flight was made.
        if (world_dir.empty()) {
            if (std::filesystem::is_directory(flight.world_dir())) {
                world_dir = flight.world_dir();
            } else {
                std::fprintf(stderr,
                             "spanbench plot: %s not found, no tower zones (give --world)\n",
                             flight.world_dir().c_str());
            }
        }
    } else if (args.Has("groundtruth")) {
        in.groundtruth = ReadTumInput(args.Get("groundtruth", ""));
    } else {
        throw UsageError("give --flight DIR or --groundtruth FILE.tum");
    }
    const std::vector<std::string> paths = args.GetAll("estimate");
    if (paths.empty()) throw UsageError("give at least one --estimate FILE.tum");
    for (const auto& p : paths) in.estimates.push_back({loop::MethodName(p), ReadTumInput(p)});
    if (!world_dir.empty()) {
        if (!std::filesystem::is_directory(world_dir)) {
            throw plot::InputError(world_dir + ": no such world directory");
        }
        const worlds::World world = worlds::LoadWorld(world_dir);
        if (reader && args.Has("world")) RequireWorldOfFlight(world, world_dir, *reader);
        in.tower_zones = plot::TowerZoneIntervals(world, in.groundtruth);
    }
    in.match_tolerance_s = args.GetDouble("tolerance-s", in.match_tolerance_s, 1e-6, 10.0);
    in.title = args.Get("title", "");
    in.width_px = args.GetInt("width", in.width_px, 16, 8192);
    in.height_px = args.GetInt("height", in.height_px, 16, 8192);
    const plot::ErrorPlotResult r = plot::ErrorPlot(in, out);
    for (const plot::ErrorSeries& s : r.series) {
        if (s.translation_m.empty()) {
            std::fprintf(stderr, "  %-12s no pose matches the ground truth (not drawn)\n",
                         s.name.c_str());
            continue;
        }
        auto mean = [](const std::vector<double>& v) {
            return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
        };
        std::fprintf(stderr,
                     "  %-12s %zu frames, %d unmatched: translation mean %.3f m, "
                     "rotation mean %.3f deg\n",
                     s.name.c_str(), s.translation_m.size(), s.unmatched, mean(s.translation_m),
                     mean(s.rotation_deg));
    }
    std::fprintf(stderr, "spanbench plot: wrote %s\n", out.c_str());
    return 0;
}

}  // namespace

int RunPlot(int argc, char** argv) {
    const Args args(argc, argv,
                    {"flight", "groundtruth", "estimate*", "world", "tolerance-s", "csv", "x", "y",
                     "xlabel", "ylabel", "title", "width", "height", "out"},
                    {"logx", "logy", "force"});
    if (args.help()) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    RefuseOutputOverInputs(args, "out", {"flight", "groundtruth", "estimate", "world", "csv"});
    ClaimOutput(args, "out", kPngOutput);
    try {
        return args.Has("csv") ? Series(args) : Errors(args);
    } catch (const plot::InputError& e) {
        std::fprintf(stderr, "spanbench plot: error: %s\n", e.what());
        return 2;
    }
}

}  // namespace spanbench::cli
