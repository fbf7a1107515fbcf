// Recording a flight to a directory (DESIGN.md "Data on disk"); `spanbench fly` is a thin shell.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "spanbench/sim/flight.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

struct RecordOptions {
    std::string out_dir;
    std::string world_dir;  ///< reference stored in meta.yaml
    LidarConfig lidar;
    ImuConfig imu;
    FlightConfig flight;  ///< its `faults` and `seed` are the ones used
    int max_frames = -1;  ///< -1: every complete scan of the flight
    int threads = 0;      ///< recorded in meta.yaml (the caller owns tbb::global_control)
    std::function<void(int done, int total)> progress;
};

struct RecordResult {
    int frames = 0;
    std::vector<int> lost_frames;
    std::int64_t firings = 0, rays = 0, points = 0;
    double raycast_s = 0.0;  ///< wall time inside the lidar simulation
    double wall_s = 0.0;     ///< whole recording, including file output
    double rays_per_s() const { return raycast_s > 0 ? rays / raycast_s : 0.0; }
    double firings_per_s() const { return raycast_s > 0 ? firings / raycast_s : 0.0; }
};

/// Writes scans/, groundtruth.tum, trajectory.tum (T_world_lidar at the IMU rate), imu.csv and,
/// last, meta.yaml with complete: true. An existing meta.yaml is removed first.
RecordResult RecordFlight(const worlds::World& world, const RecordOptions& options);

}  // namespace spanbench::sim
