// spanbench fly --world DIR --flight YAML [--sensor YAML] [--imu YAML] [--faults YAML] --out DIR
//               [--conditions YAML] [--frames N] [--threads N] [--seed N]
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "output_claim.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {

int RunFly(int argc, char** argv) {
    const Args args(argc, argv,
                    {"world", "flight", "sensor", "imu", "faults", "conditions", "out", "frames",
                     "threads", "seed"},
                    {"force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench fly --world DIR --flight FLIGHT.yaml --out DIR\n"
               "         [--sensor configs/sensors/vlp16.yaml] [--imu "
               "configs/imus/adis16448.yaml]\n"
               "         [--faults FAULTS.yaml] [--conditions configs/conditions/default.yaml]\n"
               "         [--frames N] [--threads N] [--seed N] [--force]\n"
               "Simulates the VLP-16 and IMU along the flight and records DIR/scans/*.pcd,\n"
               "groundtruth.tum, trajectory.tum, imu.csv and, last, meta.yaml (complete: true).\n"
               "--faults replaces the flight's faults: section; --seed its seed.\n"
               "--conditions: IMU/clock/mounting errors and the conductors' weather (the\n"
               "file's inspection: section); default: the realistic default.yaml\n"
               "(configs/conditions/ideal.yaml for ideal conditions).\n"
            << kForceHelp;
        return 0;
    }
    RefuseOutputOverInputs(args, "out",
                           {"world", "flight", "sensor", "imu", "faults", "conditions"});
    ClaimOutput(args, "out", kFlightOutput);
    const std::string world_dir = args.Require("world");
    if (!std::filesystem::exists(std::filesystem::path(world_dir) / "world.yaml")) {
        throw UsageError("--world " + world_dir + ": no world.yaml there (run spanbench world)");
    }
    sim::RecordOptions o;
    o.setup.world_dir = world_dir;
    o.out_dir = args.Require("out");
    const std::string flight_path = args.Require("flight");
    o.setup.flight = sim::LoadFlightConfigFile(flight_path);
    o.setup.lidar = sim::LoadLidarConfigFile(args.Get("sensor", "configs/sensors/vlp16.yaml"));
    o.setup.imu = sim::LoadImuConfigFile(args.Get("imu", "configs/imus/adis16448.yaml"));
    if (args.Has("faults")) {
        o.setup.flight.faults = sim::LoadFaultConfigFile(args.Get("faults", ""));
    }
    o.setup.conditions =
        sim::LoadConditionsFile(args.Get("conditions", "configs/conditions/default.yaml"))
            .Inspection();
    o.setup.flight.seed = args.GetSeed("seed", o.setup.flight.seed);
    o.setup.max_frames = args.GetInt("frames", -1, 1);
    const ThreadLimit threads(args);
    o.threads = threads.threads();
    o.progress = ProgressBar("fly");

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
                r.rays_per_s(), r.firings_per_s() / o.setup.lidar.firings_per_s());
    return 0;
}

}  // namespace spanbench::cli
