// spanbench export --flight DIR --format rosbag|mcap|kitti --out PATH: a recorded flight as the
// field exchanges flights (a ROS 1 bag, a ROS 2 recording in MCAP, or a KITTI odometry folder).
#include <cstdio>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "export_view.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "spanbench/sim/kitti.hpp"
#include "spanbench/sim/mcap.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::cli {

int RunExport(int argc, char** argv) {
    const Args args(argc, argv,
                    {"flight", "format", "out", "compression", "epoch", "map", "estimate*"},
                    {"force", "no-tf"});
    if (args.help()) {
        std::cout
            << "usage: spanbench export --flight DIR --format rosbag|mcap|kitti --out PATH "
               "[--force]\n"
               "                        [--epoch SECONDS] [--no-tf] [--compression zstd|lz4|none]\n"
               "                        [--map DIR] [--estimate FILE.tum ...]   (mcap)\n"
               "rosbag: a ROS 1 bag with /velodyne_points (sensor_msgs/PointCloud2, the Velodyne\n"
               "  driver's x y z intensity ring time, frame velodyne), /imu (sensor_msgs/Imu,\n"
               "  every sample, frame imu, the white noise's variance from meta.yaml's imu on\n"
               "  the covariance diagonals), /ground_truth (nav_msgs/Odometry map -> velodyne),\n"
               "  /tf (map -> base_link), /tf_static (base_link -> velodyne, imu) and\n"
               "  /spanbench/meta (meta.yaml and the epoch). `spanbench localize --bag` reads it\n"
               "  back, the flight's times bit for bit.\n"
               "mcap: a ROS 2 recording (MCAP, profile ros2, ros2msg schemas, CDR) with the same\n"
               "  topics in sensor_msgs/msg, nav_msgs/msg, tf2_msgs/msg and std_msgs/msg types.\n"
               "  Chunks of 4 MiB (--compression: zstd by default, lz4 or none), each followed by\n"
               "  its message indexes, and a summary section that indexed readers seek in. The\n"
               "  same flight gives the same bytes. `spanbench localize --bag` reads it back.\n"
               "  For viewing (Foxglove: configs/foxglove/spanbench_layout.json), once at the\n"
               "  first scan and latched: /ground_truth/path (nav_msgs/msg/Path, frame map),\n"
               "  --map DIR: the prior map (spanbench map's folder) on /map/wires (a LINE_STRIP\n"
               "    along each wire's curve, a point every 2 m) and /map/towers (a CUBE a tower),\n"
               "    visualization_msgs/msg/MarkerArray in frame map\n"
               "  --estimate FILE.tum (repeatable): a Path on /estimate/NAME, NAME the file's\n"
               "    (estimate_secant_plus.tum -> secant_plus); times are the flight's, as\n"
               "    spanbench localize writes them, stamped epoch + time like the flight\n"
               "  --epoch SECONDS  (rosbag, mcap) stamps are SECONDS + the flight's time, exact "
               "to\n"
               "                   the ns (default 1700000000, 2023-11-14 22:13:20 UTC; up to 9\n"
               "                   decimals; 0 gives the flight's own times, a first stamp of 0,\n"
               "                   which ROS 1 tf reads as \"latest\"; mcap: below 2^31 s)\n"
               "  --no-tf          (rosbag, mcap) no /tf: for a localizer that publishes its own\n"
               "                   map -> body (the truth stays on /ground_truth, /tf_static "
               "stays)\n"
               "kitti: PATH/velodyne/%06d.bin (float32 x y z reflectance), poses.txt (3x4, camera\n"
               "  0 in the first scan's frame), times.txt, calib.txt (P0-P3, Tr), as the KITTI\n"
               "  odometry devkit reads them.\n"
            << kForceHelp;
        return 0;
    }
    const std::string format = args.Require("format");
    if (format != "rosbag" && format != "mcap" && format != "kitti") {
        throw UsageError("--format '" + format + "': expected rosbag, mcap or kitti");
    }
    sim::McapExportOptions mcap;
    if (args.Has("compression")) {
        if (format != "mcap") throw UsageError("--compression needs --format mcap");
        const std::string c = args.Require("compression");
        if (c != "zstd" && c != "lz4" && c != "none") {
            throw UsageError("--compression '" + c + "': expected zstd, lz4 or none");
        }
        mcap.compression = c == "none" ? "" : c;
    }
    for (const char* o : {"map", "estimate"}) {
        if (args.Has(o) && format != "mcap") {
            throw UsageError(std::string("--") + o + " needs --format mcap");
        }
    }
    if (format == "kitti") {
        for (const char* o : {"epoch", "no-tf"}) {
            if (args.Has(o)) {
                throw UsageError(std::string("--") + o + " needs --format rosbag or mcap");
            }
        }
    }
    sim::BagExportOptions bag;
    if (args.Has("epoch")) {
        const std::optional<std::int64_t> epoch = sim::ParseBagEpoch(args.Require("epoch"));
        if (!epoch) {
            throw UsageError("--epoch '" + args.Require("epoch") +
                             "': expected seconds since 1970 in [0, 4294967296), up to 9 "
                             "decimals");
        }
        if (format == "mcap" && *epoch >= (std::int64_t(1) << 31) * 1000000000) {
            throw UsageError("--epoch '" + args.Require("epoch") +
                             "': a ROS 2 time holds at most 2147483647 s");
        }
        bag.epoch_ns = mcap.epoch_ns = *epoch;
    }
    bag.tf = mcap.tf = !args.Has("no-tf");
    const std::string out = args.Require("out");
    RefuseOutputOverInputs(args, "out", {"flight", "map", "estimate"});
    ClaimOutput(args, "out",
                format == "rosbag" ? kBagOutput
                : format == "mcap" ? kMcapOutput
                                   : kKittiOutput);
    const std::unique_ptr<sim::FlightReader> flight = OpenRecordedFlight(args.Require("flight"));
    if (args.Has("map")) mcap.map = LoadMapView(args.Require("map"));
    mcap.estimates = ReadEstimates(args.GetAll("estimate"), flight->groundtruth());
    if (format == "rosbag") {
        sim::ExportRosbag(*flight, out, bag);
    } else if (format == "mcap") {
        sim::ExportMcap(*flight, out, mcap);
    } else {
        sim::ExportKitti(*flight, out);
    }
    std::printf("export: %d scans, %zu IMU samples -> %s (%s)\n", flight->frame_count(),
                flight->imu().size(), out.c_str(), format.c_str());
    return 0;
}

}  // namespace spanbench::cli
