// A recorded flight on disk (DESIGN.md "Data on disk"): the reader the localizer side and the
// renderer use, and the writers `spanbench fly` uses.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/common/tum.hpp"

namespace spanbench::sim {

struct ScanPoint {
    float x, y, z, intensity;
    std::uint16_t ring;
    float time;           ///< s from scan start
    std::uint16_t label;  ///< worlds::Label id
};

struct RecordedFrame {
    int index = 0;
    double t_start = 0.0;
    std::vector<ScanPoint> points;
};

struct ImuRecord {
    double t = 0.0;
    Eigen::Vector3d gyro, accel;  ///< rad/s, m/s^2, IMU frame
};

class FlightReader {
  public:
    explicit FlightReader(const std::string& dir);  ///< throws std::runtime_error unless complete
    int frame_count() const;
    RecordedFrame Frame(int index) const;  ///< reads scans/NNNNNN.pcd
    const std::vector<ImuRecord>& imu() const;
    const std::vector<io::StampedPose>& groundtruth() const;  ///< T_world_lidar at scan starts
    const std::vector<io::StampedPose>& trajectory() const;   ///< dense, IMU rate
    Eigen::Isometry3d T_body_lidar() const;
    Eigen::Isometry3d T_body_imu() const;
    std::string world_dir() const;
    double scan_period_s() const;

  private:
    std::string dir_;
    int frame_count_ = 0;
    std::vector<ImuRecord> imu_;
    std::vector<io::StampedPose> groundtruth_;
    std::vector<io::StampedPose> trajectory_;
    Eigen::Isometry3d T_body_lidar_ = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_body_imu_ = Eigen::Isometry3d::Identity();
    std::string world_dir_;
    double scan_period_s_ = 0.1;
};

/// "scans/000042.pcd" inside a flight directory.
std::string ScanPath(const std::string& dir, int index);
/// Binary PCD (fields x y z intensity ring time label), written atomically.
void WritePcd(const std::string& path, const std::vector<ScanPoint>& points);
/// Reads a PCD with those fields through PCL (binary, binary_compressed or ascii).
std::vector<ScanPoint> ReadPcd(const std::string& path);
void WriteImuCsv(const std::string& path, const std::vector<ImuRecord>& records);
std::vector<ImuRecord> ReadImuCsv(const std::string& path);

}  // namespace spanbench::sim
