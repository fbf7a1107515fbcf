// spanbench fly --world DIR --flight YAML [--sensor YAML] [--imu YAML] [--faults YAML] --out DIR
//               [--frames N] [--threads N] [--seed N]
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "commands.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::cli {

namespace {

void PrintProgress(int done, int total) {
    const int width = 40;
    const int filled = total > 0 ? width * done / total : width;
    std::fprintf(stderr, "\r  fly [%.*s%*s] %d/%d", filled,
                 "########################################", width - filled, "", done, total);
    if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace

int RunFly(int argc, char** argv) {
    const Args args(
        argc, argv,
        {"world", "flight", "sensor", "imu", "faults", "out", "frames", "threads", "seed"}, {});
    if (args.help()) {
        std::cout
            << "usage: spanbench fly --world DIR --flight FLIGHT.yaml --out DIR\n"
               "         [--sensor configs/sensors/vlp16.yaml] [--imu "
               "configs/imus/adis16448.yaml]\n"
               "         [--faults FAULTS.yaml] [--frames N] [--threads N] [--seed N]\n"
               "Simulates the VLP-16 and IMU along the flight and records DIR/scans/*.pcd,\n"
               "groundtruth.tum, trajectory.tum, imu.csv and, last, meta.yaml (complete: true).\n"
               "--faults replaces the flight's faults: section; --seed its seed.\n";
        return 0;
    }
    const std::string world_dir = args.Require("world");
    if (!std::filesystem::exists(std::filesystem::path(world_dir) / "world.yaml")) {
        throw UsageError("--world " + world_dir + ": no world.yaml there (run spanbench world)");
    }
    sim::RecordOptions o;
    o.world_dir = world_dir;
    o.out_dir = args.Require("out");
    const std::string flight_path = args.Require("flight");
    o.flight = sim::LoadFlightConfigFile(flight_path);
    o.lidar = sim::LoadLidarConfigFile(args.Get("sensor", "configs/sensors/vlp16.yaml"));
    o.imu = sim::LoadImuConfigFile(args.Get("imu", "configs/imus/adis16448.yaml"));
    if (args.Has("faults")) o.flight.faults = sim::LoadFaultConfigFile(args.Get("faults", ""));
    if (args.Has("seed")) o.flight.seed = static_cast<std::uint64_t>(args.GetInt("seed", 1));
    o.max_frames = args.GetInt("frames", -1);
    if (args.Has("frames") && o.max_frames < 1) throw UsageError("--frames must be >= 1");
    o.threads = args.GetInt("threads", tbb::info::default_concurrency());
    if (o.threads < 1) throw UsageError("--threads must be >= 1");
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(o.threads));
    if (isatty(STDERR_FILENO)) o.progress = PrintProgress;

    const worlds::World world = worlds::LoadWorld(world_dir);
    sim::RecordResult r;
    try {
        r = sim::RecordFlight(world, o);
    } catch (const std::invalid_argument& e) {  // the flight or faults do not fit this world
        throw UsageError((args.Has("faults") ? args.Get("faults", "") : flight_path) + ": " +
                         e.what());
    }
    std::printf("recorded %d frames (%zu lost) to %s: %lld points, %.3g rays/s, %.1fx real time\n",
                r.frames, r.lost_frames.size(), o.out_dir.c_str(), static_cast<long long>(r.points),
                r.rays_per_s(), r.firings_per_s() / o.lidar.firings_per_s());
    return 0;
}

}  // namespace spanbench::cli
