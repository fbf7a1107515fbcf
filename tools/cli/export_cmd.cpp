// spanbench export --flight DIR --format rosbag|mcap|kitti --out PATH: a recorded flight as the
// field exchanges flights (a ROS 1 bag, a ROS 2 recording in MCAP, or a KITTI odometry folder).
#include <cstdio>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "spanbench/sim/kitti.hpp"
#include "spanbench/sim/mcap.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::cli {

int RunExport(int argc, char** argv) {
    const Args args(argc, argv, {"flight", "format", "out", "compression"}, {"force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench export --flight DIR --format rosbag|mcap|kitti --out PATH "
               "[--force]\n"
               "                        [--compression zstd|lz4|none]\n"
               "rosbag: a ROS 1 bag with /velodyne_points (sensor_msgs/PointCloud2, the Velodyne\n"
               "  driver's x y z intensity ring time, frame velodyne), /imu (sensor_msgs/Imu,\n"
               "  every sample, frame imu), /ground_truth (nav_msgs/Odometry map -> velodyne),\n"
               "  /tf (map -> base_link), /tf_static (base_link -> velodyne, imu) and\n"
               "  /spanbench/meta (meta.yaml); the flight's stamps. `spanbench localize --bag`\n"
               "  reads it back.\n"
               "mcap: a ROS 2 recording (MCAP, profile ros2, ros2msg schemas, CDR) with the same\n"
               "  topics in sensor_msgs/msg, nav_msgs/msg, tf2_msgs/msg and std_msgs/msg types,\n"
               "  stamps 1700000000 s + the flight's time, /imu covariances from meta.yaml's imu\n"
               "  (the white noise's variance), /spanbench/meta (meta.yaml and the epoch). Chunks\n"
               "  of 4 MiB (--compression: zstd by default, lz4 or none), each followed by its\n"
               "  message indexes, and a summary section that indexed readers seek in.\n"
               "  The same flight gives the same bytes. `spanbench localize --bag` reads it back.\n"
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
    const std::string out = args.Require("out");
    RefuseOutputOverInputs(args, "out", {"flight"});
    ClaimOutput(args, "out",
                format == "rosbag" ? kBagOutput
                : format == "mcap" ? kMcapOutput
                                   : kKittiOutput);
    const std::unique_ptr<sim::FlightReader> flight = OpenRecordedFlight(args.Require("flight"));
    if (format == "rosbag") {
        sim::ExportRosbag(*flight, out);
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
