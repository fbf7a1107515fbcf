// spanbench's own decoding of the ROS messages a bag holds, from a record's raw bytes: every
// length prefix is checked against the bytes left before anything is allocated (ROS's
// deserializers resize a vector to a 32-bit length read from the data before checking it), and
// the record must be used whole. Then the messages' meaning: a cloud's point times, an IMU
// sample, a pose. Included only by rosbag_*.cpp and the bag fuzz target.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::sim::rosbag_io {

/// The message serialized in `data` into `*out`; throws io::DataError naming `where` ("bag:
/// topic '/x' message N") on bytes that are not one.
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            sensor_msgs::PointCloud2* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            sensor_msgs::Imu* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            nav_msgs::Odometry* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            geometry_msgs::PoseStamped* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            tf2_msgs::TFMessage* out);
void Decode(const std::uint8_t* data, std::size_t size, const std::string& where,
            std_msgs::String* out);

/// An IMU message as a sample, its time the stamp less `epoch_ns`; throws io::DataError naming
/// `where` unless its rates and accelerations are finite.
ImuRecord ImuSample(const sensor_msgs::Imu& imu, const std::string& where,
                    std::int64_t epoch_ns = 0);

/// A pose at time `t`, built as io::ParseTumLine builds it from its TUM text (so a spanbench
/// export, whose numbers are that text's, reads back bit for bit); throws io::DataError naming
/// `where` on a non-finite number or a quaternion that is not a unit one.
io::StampedPose PoseSample(double t, const geometry_msgs::Pose& p, const std::string& where);

/// The flight's setup (scan period, mounts, world) from a spanbench export's /spanbench/meta
/// text (its meta.yaml), and in `*epoch_ns` its bag_epoch_s (0 when absent: an export whose
/// stamps were the flight's times); throws config::ConfigError or io::DataError naming `where`.
FlightRecord MetaSetup(const std::string& text, const std::string& where, std::int64_t* epoch_ns);

/// Throws io::DataError naming `file` and `scan` ("topic '/x': scan N") unless every point's
/// time is finite and within 1.5 scan periods of the scan's stamp (a driver's stamps read with
/// the wrong unit would move the points, not fail).
void CheckPointTimes(const std::vector<ScanPoint>& points, double scan_period_s,
                     const std::string& file, const std::string& scan);

}  // namespace spanbench::sim::rosbag_io
