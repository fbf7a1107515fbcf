// Flights as ROS 2 recordings in MCAP (target spanbench_mcap; no ROS dependency): the export of
// a recording and a reader of anyone's MCAP files as a FrameSource. Topics, frames and what a
// reader accepts are in docs/sim-model.md ("ROS bags and KITTI folders").
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {

/// A prior map as a recording draws it, as plain geometry in the map frame [m] (the CLI samples
/// the localizer's map into it: sim does not depend on the localizer).
struct McapMapView {
    std::vector<std::vector<Eigen::Vector3d>> wires;  ///< each wire's curve as a polyline
    struct Box {
        Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
    };
    std::vector<Box> towers;
};

/// A trajectory to show beside the flight: poses in the flight's time (as groundtruth.tum and
/// `spanbench localize` give them), T_map_lidar.
struct McapTrajectory {
    std::string name;  ///< the topic is /estimate/<name>
    std::string file;  ///< where the poses came from (in messages)
    std::vector<io::StampedPose> poses;
};

/// How a flight becomes an MCAP file.
struct McapExportOptions {
    /// Stamps are epoch + flight time, in nanoseconds since the Unix epoch (2023-11-14 22:13:20
    /// UTC by default); in [0, 2^31) s, the range of builtin_interfaces/Time.
    std::int64_t epoch_ns = 1700000000LL * 1000000000LL;
    std::string compression = "zstd";      ///< of the chunks: "zstd", "lz4" or "" (none)
    std::uint64_t chunk_bytes = 4u << 20;  ///< a chunk is closed once it holds this many
    bool tf = true;  ///< the ground truth on /tf too (off: for a localizer publishing its own)
    /// The map on /map/wires and /map/towers (visualization_msgs/msg/MarkerArray).
    std::optional<McapMapView> map;
    /// Each on /estimate/<name> (nav_msgs/msg/Path).
    std::vector<McapTrajectory> estimates;
};

/// Whether the file at `path` starts with MCAP's magic (the readers choose by it).
bool IsMcapFile(const std::string& path);

/// Writes `flight` to `path` (atomically; the same bytes for the same flight and options):
/// profile ros2, ros2msg schemas, CDR messages: /velodyne_points (sensor_msgs/msg/PointCloud2
/// in the Velodyne driver's layout x y z intensity ring time, frame velodyne), /imu (every
/// sample, frame imu, the white noise's variance from meta.yaml's imu on the covariance
/// diagonals), /ground_truth (nav_msgs/msg/Odometry map -> velodyne at each scan start), /tf
/// (map -> base_link at each scan start), /tf_static (base_link -> velodyne, base_link -> imu)
/// and /spanbench/meta (std_msgs/msg/String: meta.yaml and a last line bag_epoch_s). For
/// viewing, at the first scan's stamp, once: /ground_truth/path (nav_msgs/msg/Path, every scan
/// start), with `options.map` /map/wires (a LINE_STRIP a wire) and /map/towers (a CUBE a tower),
/// and a Path per estimate; their channels offer transient_local QoS (latched). Chunked,
/// each chunk followed by its message indexes; a summary section (schemas, channels,
/// statistics, chunk indexes, summary offsets); CRCs of chunks, data and summary. Throws
/// io::DataError or config::ConfigError (bad flight) or io::WriteError.
void ExportMcap(const FlightReader& flight, const std::string& path,
                const McapExportOptions& options = {});

/// An MCAP recording as a FrameSource: one frame per message on the lidar topic, in stamp
/// order; chunks uncompressed, zstd or lz4. With /spanbench/meta (a spanbench export) the
/// set-up is the flight's meta.yaml, its epoch is subtracted from every stamp and everything
/// reads back bit for bit; otherwise times are the stamps, the extrinsic is looked up in
/// /tf_static and the scan period is the median stamp step.
class McapReader : public FrameSource {
  public:
    /// Throws io::DataError naming the file and what is wrong: truncated, a bad CRC, another
    /// compression, a topic missing or of another schema, a malformed message.
    explicit McapReader(const std::string& path, const BagTopics& topics = {});
    ~McapReader() override;
    const FlightRecord& record() const override;
    RecordedFrame Next() override;
    int next_index() const override;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace spanbench::sim
