// spanbench localize --map M --flight F|--bag B --method NAME --out DIR [--config YAML]
// [--frames N]. A thin shell over loop::Localize: writes estimate_NAME.tum (one pose per frame, at
// the scan start) and timing.csv (keeping other methods' rows).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/sim/mcap.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::cli {

int RunLocalize(int argc, char** argv) {
    const Args args(argc, argv,
                    {"map", "flight", "bag", "lidar-topic", "imu-topic", "gt-topic", "method",
                     "out", "config", "frames", "threads"},
                    {"force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench localize --map DIR (--flight DIR | --bag FILE) --method NAME\n"
               "         --out DIR [--config configs/localizer/NAME.yaml] [--frames N] [--threads "
               "N]\n"
               "         [--lidar-topic /velodyne_points] [--imu-topic /imu]\n"
               "         [--gt-topic /ground_truth] [--force]\n"
               "--bag: a ROS 1 bag, or a ROS 2 recording in MCAP (told apart by their first "
               "bytes;\n"
               "chunks uncompressed, zstd or lz4): sensor_msgs/PointCloud2 scans (x y z, and\n"
               "intensity, ring, time/t/timestamp when present), sensor_msgs/Imu, the ground\n"
               "truth (nav_msgs/Odometry or geometry_msgs/PoseStamped) for the known start, and\n"
               "/tf_static for the extrinsics of anyone's recording.\n"
               "methods: csm imu_csm ndt gicp secant secant_plus lio. Starts from the flight's\n"
               "first ground-truth pose (the paper's known start). Writes OUT/estimate_NAME.tum\n"
               "and timing.csv.\n"
               "A missing method config is an error (exit 2).\n"
               "An earlier localize output at --out without this method's estimate gets it\n"
               "added (the other methods' files kept); its estimate is replaced only with\n"
               "--force. Any other existing --out is refused (exit 2).\n";
        return 0;
    }
    const std::string method = args.Require("method");
    const std::string out = args.Require("out");
    RefuseOutputOverInputs(args, "out", {"map", "flight", "bag", "config"});
    // Adding a method to an earlier localize output replaces none of its files.
    ClaimOutput(args, "out", kEstimatesOutput,
                IsOutputOf(out, kEstimatesOutput) &&
                    !std::filesystem::exists(out + "/estimate_" + method + ".tum"));
    const ThreadLimit threads(args);
    const localizer::PriorMap map = localizer::LoadMap(args.Require("map"));
    if (args.Has("flight") == args.Has("bag")) throw UsageError("give one of --flight and --bag");
    if (!args.Has("bag")) {
        for (const char* o : {"lidar-topic", "imu-topic", "gt-topic"}) {
            if (args.Has(o)) throw UsageError(std::string("--") + o + " needs --bag");
        }
    }
    std::unique_ptr<sim::FrameSource> flight;
    if (args.Has("bag")) {
        sim::BagTopics topics;
        topics.lidar = args.Get("lidar-topic", topics.lidar);
        topics.imu = args.Get("imu-topic", topics.imu);
        topics.ground_truth = args.Get("gt-topic", topics.ground_truth);
        const std::string bag = args.Require("bag");
        if (sim::IsMcapFile(bag)) {
            flight = std::make_unique<sim::McapReader>(bag, topics);
        } else {
            flight = std::make_unique<sim::BagReader>(bag, topics);
        }
    } else {
        flight = OpenRecordedFlight(args.Require("flight"));
    }
    if (flight->frame_count() < 1) throw UsageError("the flight has no frames");
    int frames = -1;
    frames = args.GetInt("frames", -1, 1);
    const loop::MethodSpec spec{method,
                                args.Get("config", "configs/localizer/" + method + ".yaml")};
    const std::vector<loop::MethodRun> runs =
        loop::Localize(*flight, {spec}, map, frames, ProgressBar(method));
    const loop::MethodRun& run = runs.front();

    // Staged: the earlier methods' estimates are copied in, the result renamed into place.
    io::StagedDir stage(out, "timing.csv", /*keep=*/true);
    std::ostringstream previous;
    if (std::filesystem::exists(stage.path() + "/timing.csv")) {
        previous << std::ifstream(stage.path() + "/timing.csv").rdbuf();
    }
    io::WriteTum(stage.path() + "/estimate_" + method + ".tum", run.estimate);
    io::WriteTextAtomically(stage.path() + "/timing.csv", loop::TimingCsv(runs, previous.str()));
    stage.Commit();
    double total_ms = 0.0;
    for (const loop::FrameLog& f : run.log) total_ms += f.wall_ms;
    std::printf("%s: %zu frames, %d lost, %.2f ms/frame mean -> %s/estimate_%s.tum\n",
                method.c_str(), run.log.size(), run.lost_frames, total_ms / run.log.size(),
                out.c_str(), method.c_str());
    return 0;
}

}  // namespace spanbench::cli
