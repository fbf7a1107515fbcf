// Flights as ROS 1 bags (target spanbench_rosbag; no ROS type in this header): the export of a
// recording and a reader of anyone's bags as a FrameSource. Topics, frames and fields are in
// sim/README.md ("ROS bags and KITTI folders").
#pragma once

#include <memory>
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

/// Writes `flight` to `bag_path` (atomically): /velodyne_points (PointCloud2 in the Velodyne
/// driver's layout x y z intensity ring time, frame velodyne), /imu (every sample, frame imu),
/// /ground_truth (Odometry map -> velodyne at each scan start, as groundtruth.tum), /tf
/// (map -> base_link at each scan start), /tf_static (base_link -> velodyne, base_link -> imu)
/// and /spanbench/meta (std_msgs/String, the flight's meta.yaml). Stamps are the flight's.
/// Throws io::DataError (bad flight) or io::WriteError.
void ExportRosbag(const FlightReader& flight, const std::string& bag_path);

/// A ROS 1 bag as a FrameSource: one frame per message on the lidar topic, in stamp order.
/// With /spanbench/meta present (a spanbench export) the set-up (extrinsics, scan period) is
/// the flight's meta.yaml and everything reads back bit for bit; otherwise the extrinsic is
/// looked up in /tf_static and the scan period is the median stamp step.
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
