// spanbench localize --map M --flight F --method NAME --out DIR [--config YAML] [--frames N]
// Runs one localizer over a recorded flight: sim types are converted to localizer types here,
// never inside localizer/. Writes estimate_NAME.tum (one pose per frame, at the scan start)
// and timing.csv.
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_adapter.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/tum.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::cli {

int RunLocalize(int argc, char** argv) {
    const Args args(argc, argv, {"map", "flight", "method", "out", "config", "frames", "threads"},
                    {});
    if (args.help()) {
        std::cout
            << "usage: spanbench localize --map DIR --flight DIR --method NAME --out DIR\n"
               "         [--config configs/localizer/NAME.yaml] [--frames N] [--threads N]\n"
               "methods: csm imu_csm ndt gicp secant. Starts from the flight's first ground-truth\n"
               "pose (the paper's known start). Writes OUT/estimate_NAME.tum and timing.csv.\n";
        return 0;
    }
    const std::string method = args.Require("method");
    const std::string out = args.Require("out");
    const int threads = args.GetInt("threads", tbb::info::default_concurrency());
    if (threads < 1) throw UsageError("--threads must be >= 1");
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const localizer::PriorMap map = localizer::LoadMap(args.Require("map"));
    const FlightAdapter flight(args.Require("flight"));
    if (flight.frames() < 1) throw UsageError("the flight has no frames");
    const localizer::LocalizerInit init = flight.Init();
    std::string config = args.Get("config", "configs/localizer/" + method + ".yaml");
    std::unique_ptr<localizer::Localizer> loc =
        args.Has("config") || std::filesystem::exists(config)
            ? localizer::MakeLocalizerFromFile(method, config, map, init)
            : localizer::MakeLocalizer(method, YAML::Node(), "<defaults>", map, init);
    int frames = flight.frames();
    if (args.Has("frames")) frames = std::min(frames, std::max(1, args.GetInt("frames", 1)));

    std::vector<io::StampedPose> poses;
    std::ostringstream timing;
    // timing.csv holds every method run into this directory: keep the other methods' rows.
    timing << "method,frame,t,wall_ms,status,score,iterations\n";
    {
        std::ifstream old(out + "/timing.csv");
        std::string row;
        std::getline(old, row);  // header
        while (std::getline(old, row)) {
            if (row.rfind(method + ",", 0) != 0 && !row.empty()) timing << row << "\n";
        }
    }
    int lost = 0;
    double total_ms = 0.0;
    for (int k = 0; k < frames; ++k) {
        const localizer::LidarFrame frame = flight.Frame(k);
        const localizer::FrameResult r = loc->process(frame, flight.ImuSince(k));
        poses.push_back({frame.t_start, r.T_map_lidar});
        lost += r.status == localizer::Status::kLost;
        total_ms += r.wall_ms;
        char line[160];
        std::snprintf(line, sizeof(line), "%s,%d,%.6f,%.3f,%s,%.4f,%d\n", method.c_str(), k,
                      frame.t_start, r.wall_ms, localizer::StatusName(r.status), r.score,
                      r.iterations);
        timing << line;
        if (isatty(STDERR_FILENO))
            std::fprintf(stderr, "\r  %s %d/%d", method.c_str(), k + 1, frames);
    }
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
    std::filesystem::create_directories(out);
    io::WriteTum(out + "/estimate_" + method + ".tum", poses);
    io::WriteTextAtomically(out + "/timing.csv", timing.str());
    std::printf("%s: %d frames, %d lost, %.2f ms/frame mean -> %s/estimate_%s.tum\n",
                method.c_str(), frames, lost, total_ms / frames, out.c_str(), method.c_str());
    return 0;
}

}  // namespace spanbench::cli
