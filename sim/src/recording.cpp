// FlightReader and the text files of a recording (imu.csv).
#include "spanbench/sim/recording.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/lidar_config.hpp"

namespace spanbench::sim {

std::string ScanPath(const std::string& dir, int index) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.pcd", index);
    return (std::filesystem::path(dir) / "scans" / name).string();
}

void WriteImuCsv(const std::string& path, const std::vector<ImuRecord>& records) {
    io::WriteAtomically(path, [&](std::ostream& out) {
        out << "t,gx,gy,gz,ax,ay,az\n";
        char line[256];
        for (const ImuRecord& r : records) {
            std::snprintf(line, sizeof(line), "%.9f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", r.t,
                          r.gyro.x(), r.gyro.y(), r.gyro.z(), r.accel.x(), r.accel.y(),
                          r.accel.z());
            out << line;
        }
    });
}

std::vector<ImuRecord> ReadImuCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::vector<ImuRecord> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (n == 1 || line.empty()) continue;  // header
        ImuRecord r;
        double v[7];
        char sep;
        std::istringstream ss(line);
        ss >> v[0];
        for (int i = 1; i < 7; ++i) ss >> sep >> v[i];
        if (!ss) throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 7 numbers");
        r.t = v[0];
        r.gyro = Eigen::Vector3d(v[1], v[2], v[3]);
        r.accel = Eigen::Vector3d(v[4], v[5], v[6]);
        out.push_back(r);
    }
    return out;
}

FlightReader::FlightReader(const std::string& dir) : dir_(dir) {
    const std::string meta_path = (std::filesystem::path(dir) / "meta.yaml").string();
    if (!std::filesystem::exists(meta_path)) {
        throw std::runtime_error(dir + ": not a complete recording (no meta.yaml)");
    }
    try {
        const YAML::Node meta = YAML::LoadFile(meta_path);
        if (!meta["complete"] || !meta["complete"].as<bool>()) {
            throw std::runtime_error(meta_path + ": recording is not complete");
        }
        frame_count_ = meta["frames"].as<int>();
        scan_period_s_ = meta["scan_period_s"].as<double>();
        world_dir_ = meta["world"]["dir"].as<std::string>();
        T_body_lidar_ = ReadPose(config::Reader(meta["sensor"]["T_body_lidar"], meta_path));
        T_body_imu_ = ReadPose(config::Reader(meta["imu"]["T_body_imu"], meta_path));
    } catch (const YAML::Exception& e) {
        throw std::runtime_error(meta_path + ": " + e.what());
    } catch (const config::ConfigError& e) {
        throw std::runtime_error(e.what());
    }
    const std::filesystem::path d(dir);
    groundtruth_ = io::ReadTum((d / "groundtruth.tum").string());
    trajectory_ = io::ReadTum((d / "trajectory.tum").string());
    imu_ = ReadImuCsv((d / "imu.csv").string());
    if (static_cast<int>(groundtruth_.size()) != frame_count_) {
        throw std::runtime_error(dir + ": groundtruth.tum has " +
                                 std::to_string(groundtruth_.size()) + " poses for " +
                                 std::to_string(frame_count_) + " frames");
    }
}

int FlightReader::frame_count() const { return frame_count_; }

RecordedFrame FlightReader::Frame(int index) const {
    if (index < 0 || index >= frame_count_) {
        throw std::out_of_range("frame " + std::to_string(index) + " of " +
                                std::to_string(frame_count_));
    }
    RecordedFrame f;
    f.index = index;
    f.t_start = groundtruth_[index].t;
    f.points = ReadPcd(ScanPath(dir_, index));
    return f;
}

const std::vector<ImuRecord>& FlightReader::imu() const { return imu_; }
const std::vector<io::StampedPose>& FlightReader::groundtruth() const { return groundtruth_; }
const std::vector<io::StampedPose>& FlightReader::trajectory() const { return trajectory_; }
Eigen::Isometry3d FlightReader::T_body_lidar() const { return T_body_lidar_; }
Eigen::Isometry3d FlightReader::T_body_imu() const { return T_body_imu_; }
std::string FlightReader::world_dir() const { return world_dir_; }
double FlightReader::scan_period_s() const { return scan_period_s_; }

}  // namespace spanbench::sim
