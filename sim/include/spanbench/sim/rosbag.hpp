// Flights as ROS 1 bags (target spanbench_rosbag; no ROS type in this header): the export of a
// recording and a reader of anyone's bags as a FrameSource. Topics, frames and fields are in
// sim/README.md ("ROS bags and KITTI folders").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/recording.hpp"

namespace spanbench::sim {

/// The topics the reader takes its data from.
struct BagTopics {
    std::string lidar = "/velodyne_points";  ///< sensor_msgs/PointCloud2
    std::string imu = "/imu";                ///< sensor_msgs/Imu
    /// nav_msgs/Odometry or geometry_msgs/PoseStamped: the known start (and the record's
    /// ground truth).
    std::string ground_truth = "/ground_truth";
};

/// The wall-clock time of a flight's time 0 that a bag's stamps count from when not given.
inline constexpr std::int64_t kDefaultBagEpochNs = 1700000000LL * 1000000000LL;

/// How a flight becomes a bag.
struct BagExportOptions {
    /// Stamps are epoch + flight time, in nanoseconds since the Unix epoch; in [0, 2^32) s.
    std::int64_t epoch_ns = kDefaultBagEpochNs;
    /// /tf (map -> base_link, the ground truth of the body); off where a localizer publishes
    /// its own and the bag's would give the body a second parent.
    bool tf = true;
};

/// An epoch as decimal seconds ("1700000000", "1700000000.25"; up to 9 decimals) in
/// nanoseconds, exactly; nullopt unless it is such a number in [0, 2^32) s.
std::optional<std::int64_t> ParseBagEpoch(const std::string& seconds);
/// The inverse: "1700000000.000000000".
std::string FormatBagEpoch(std::int64_t epoch_ns);

/// Writes `flight` to `bag_path` (atomically): /velodyne_points (PointCloud2 in the Velodyne
/// driver's layout x y z intensity ring time, frame velodyne), /imu (every sample, frame imu,
/// white-noise covariances from meta.yaml's imu), /ground_truth (Odometry map -> velodyne at
/// each scan start, as groundtruth.tum), /tf (map -> base_link at each scan start; unless
/// options.tf is false), /tf_static (base_link -> velodyne, base_link -> imu) and
/// /spanbench/meta (std_msgs/String: the flight's meta.yaml and a last line bag_epoch_s).
/// Stamps are options.epoch_ns + the flight's times, exact to the nanosecond. Throws
/// io::DataError or config::ConfigError (bad flight, or a stamp outside a ROS stamp's range) or
/// io::WriteError.
void ExportRosbag(const FlightReader& flight, const std::string& bag_path,
                  const BagExportOptions& options = {});

/// A ROS 1 bag as a FrameSource: one frame per message on the lidar topic, in stamp order.
/// With /spanbench/meta present (a spanbench export) the set-up (extrinsics, scan period) is
/// the flight's meta.yaml, its bag_epoch_s is subtracted from every stamp and everything reads
/// back bit for bit; otherwise times are the stamps, the extrinsic is looked up in /tf_static
/// and the scan period is the median stamp step.
class BagReader : public FrameSource {
  public:
    /// Throws io::DataError naming the bag and the topic, field or frame that is missing or
    /// malformed (an unreadable or truncated file names the file).
    explicit BagReader(const std::string& bag_path, const BagTopics& topics = {});
    ~BagReader() override;
    const FlightRecord& record() const override;
    /// Throws io::DataError naming the topic, message and field of a malformed cloud.
    RecordedFrame Next() override;
    int next_index() const override;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace spanbench::sim
