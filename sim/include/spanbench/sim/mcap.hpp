// Flights as ROS 2 recordings in MCAP (target spanbench_mcap; no ROS dependency): the export of
// a recording and a reader of anyone's MCAP files as a FrameSource. Topics, frames and what a
// reader accepts are in docs/sim-model.md ("ROS bags and KITTI folders").
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/rosbag.hpp"

namespace spanbench::sim {

/// How a flight becomes an MCAP file.
struct McapExportOptions {
    /// Stamps are epoch + flight time, in nanoseconds since the Unix epoch (2023-11-14 22:13:20
    /// UTC by default); in [0, 2^31) s, the range of builtin_interfaces/Time.
    std::int64_t epoch_ns = 1700000000LL * 1000000000LL;
    std::string compression = "zstd";      ///< of the chunks: "zstd", "lz4" or "" (none)
    std::uint64_t chunk_bytes = 4u << 20;  ///< a chunk is closed once it holds this many
    bool tf = true;  ///< the ground truth on /tf too (off: for a localizer publishing its own)
};

/// Whether the file at `path` starts with MCAP's magic (the readers choose by it).
bool IsMcapFile(const std::string& path);

/// Writes `flight` to `path` (atomically; the same bytes for the same flight and options):
/// profile ros2, ros2msg schemas, CDR messages: /velodyne_points (sensor_msgs/msg/PointCloud2
/// in the Velodyne driver's layout x y z intensity ring time, frame velodyne), /imu (every
/// sample, frame imu, the white noise's variance from meta.yaml's imu on the covariance
/// diagonals), /ground_truth (nav_msgs/msg/Odometry map -> velodyne at each scan start), /tf
/// (map -> base_link at each scan start), /tf_static (base_link -> velodyne, base_link -> imu)
/// and /spanbench/meta (std_msgs/msg/String: meta.yaml and a last line bag_epoch_s). Chunked,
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
