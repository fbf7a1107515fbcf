// A recorded flight on disk (docs/design.md "Data on disk"): the reader the localizer side and the
// renderer use, and the writers `spanbench fly` uses.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::sim {

/// A recording on disk as a FrameSource (Next() reads the scans in order) with random access.
class FlightReader : public FrameSource {
  public:
    /// Throws io::DataError or config::ConfigError (both name the file) unless `dir` holds a
    /// complete recording: meta.yaml with complete: true, valid TUM and IMU files, every scan.
    explicit FlightReader(const std::string& dir);
    const FlightRecord& record() const override { return record_; }
    RecordedFrame Next() override { return Frame(next_++); }
    int next_index() const override { return next_; }
    RecordedFrame Frame(int index) const;  ///< reads scans/NNNNNN.pcd
    const std::vector<ImuRecord>& imu() const { return record_.imu; }
    /// T_world_lidar at scan starts.
    const std::vector<io::StampedPose>& groundtruth() const { return record_.groundtruth; }
    /// Dense, IMU rate.
    const std::vector<io::StampedPose>& trajectory() const { return record_.trajectory; }
    Eigen::Isometry3d T_body_lidar() const { return record_.T_body_lidar; }
    Eigen::Isometry3d T_body_imu() const { return record_.T_body_imu; }
    std::string world_dir() const { return record_.world_dir; }
    double scan_period_s() const { return record_.scan_period_s; }
    const std::string& dir() const { return dir_; }

  private:
    std::string dir_;
    FlightRecord record_;
    int next_ = 0;
};

/// The set-up fields of meta.yaml (frames, scan_period_s, world.dir, the sensor's T_body_lidar,
/// the IMU's T_body_imu, the removed wire sections `wire_gaps`) into `record`. Throws
/// std::runtime_error naming `path`.
void ReadFlightSetup(const YAML::Node& meta, const std::string& path, FlightRecord& record);

/// "scans/000042.pcd" inside a flight directory.
std::string ScanPath(const std::string& dir, int index);
/// Binary PCD (fields x y z intensity ring time label), written atomically.
void WritePcd(const std::string& path, const std::vector<ScanPoint>& points);
/// Reads a PCD with those fields as PCL writes it (binary, binary_compressed or ascii), each
/// value finite; throws io::DataError naming the file otherwise.
std::vector<ScanPoint> ReadPcd(const std::string& path);
void WriteImuCsv(const std::string& path, const std::vector<ImuRecord>& records);
/// imu.csv: the header line, then at least one line of 7 finite numbers, t strictly
/// increasing; throws io::DataError("name:line: ...") otherwise.
std::vector<ImuRecord> ParseImuCsv(const std::string& text, const std::string& name);
std::vector<ImuRecord> ReadImuCsv(const std::string& path);

}  // namespace spanbench::sim
