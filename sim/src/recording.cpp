// FlightReader, the text files of a recording (imu.csv), the stored precision of poses and IMU
// samples, and the one scan-in-world function.
#include "spanbench/sim/recording.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/lidar_config.hpp"

namespace spanbench::sim {

namespace {

std::string FormatImuLine(const ImuRecord& r) {
    char line[256];
    std::snprintf(line, sizeof(line), "%.9f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", r.t, r.gyro.x(),
                  r.gyro.y(), r.gyro.z(), r.accel.x(), r.accel.y(), r.accel.z());
    return line;
}

// One imu.csv data line; false unless it holds 7 numbers.
bool ParseImuLine(const std::string& line, ImuRecord& r) {
    double v[7];
    char sep;
    std::istringstream ss(line);
    ss >> v[0];
    for (int i = 1; i < 7; ++i) ss >> sep >> v[i];
    if (!ss) return false;
    r.t = v[0];
    r.gyro = Eigen::Vector3d(v[1], v[2], v[3]);
    r.accel = Eigen::Vector3d(v[4], v[5], v[6]);
    return true;
}

}  // namespace

io::StampedPose StoredPose(const io::StampedPose& pose) {
    return io::ParseTumLine(io::FormatTumLine(pose)).value();
}

ImuRecord StoredImu(const ImuRecord& sample) {
    ImuRecord r;
    ParseImuLine(FormatImuLine(sample), r);
    return r;
}

std::vector<Eigen::Vector3d> ScanInWorld(const RecordedFrame& frame,
                                         const std::vector<io::StampedPose>& trajectory) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(frame.points.size());
    for (const ScanPoint& p : frame.points) {
        const Eigen::Isometry3d T = io::InterpolatePose(trajectory, frame.t_start + p.time);
        out.push_back(T * Eigen::Vector3d(p.x, p.y, p.z));
    }
    return out;
}

FrameList::FrameList(FrameSource& source) : record_(source.record()) {
    while (source.next_index() < source.frame_count()) frames_.push_back(source.Next());
}

RecordedFrame FrameList::Next() {
    if (next_ >= static_cast<int>(frames_.size())) {
        throw std::out_of_range("frame " + std::to_string(next_) + " of " +
                                std::to_string(frames_.size()));
    }
    return frames_[next_++];
}

std::string ScanPath(const std::string& dir, int index) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.pcd", index);
    return (std::filesystem::path(dir) / "scans" / name).string();
}

void WriteImuCsv(const std::string& path, const std::vector<ImuRecord>& records) {
    io::WriteAtomically(path, [&](std::ostream& out) {
        out << "t,gx,gy,gz,ax,ay,az\n";
        for (const ImuRecord& r : records) out << FormatImuLine(r);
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
        if (!ParseImuLine(line, r)) {
            throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 7 numbers");
        }
        out.push_back(r);
    }
    return out;
}

void ReadFlightSetup(const YAML::Node& meta, const std::string& path, FlightRecord& record) {
    try {
        record.frames = meta["frames"].as<int>();
        record.scan_period_s = meta["scan_period_s"].as<double>();
        record.world_dir = meta["world"]["dir"].as<std::string>();
        record.T_body_lidar = ReadPose(config::Reader(meta["sensor"]["T_body_lidar"], path));
        record.T_body_imu = ReadPose(config::Reader(meta["imu"]["T_body_imu"], path));
    } catch (const YAML::Exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    } catch (const config::ConfigError& e) {
        throw std::runtime_error(e.what());
    }
}

FlightReader::FlightReader(const std::string& dir) : dir_(dir) {
    const std::string meta_path = (std::filesystem::path(dir) / "meta.yaml").string();
    if (!std::filesystem::exists(meta_path)) {
        throw std::runtime_error(dir + ": not a complete recording (no meta.yaml)");
    }
    YAML::Node meta;
    try {
        meta = YAML::LoadFile(meta_path);
        if (!meta["complete"] || !meta["complete"].as<bool>()) {
            throw std::runtime_error(meta_path + ": recording is not complete");
        }
    } catch (const YAML::Exception& e) {
        throw std::runtime_error(meta_path + ": " + e.what());
    }
    ReadFlightSetup(meta, meta_path, record_);
    const std::filesystem::path d(dir);
    record_.groundtruth = io::ReadTum((d / "groundtruth.tum").string());
    record_.trajectory = io::ReadTum((d / "trajectory.tum").string());
    record_.imu = ReadImuCsv((d / "imu.csv").string());
    if (static_cast<int>(record_.groundtruth.size()) != record_.frames) {
        throw std::runtime_error(dir + ": groundtruth.tum has " +
                                 std::to_string(record_.groundtruth.size()) + " poses for " +
                                 std::to_string(record_.frames) + " frames");
    }
}

RecordedFrame FlightReader::Frame(int index) const {
    if (index < 0 || index >= record_.frames) {
        throw std::out_of_range("frame " + std::to_string(index) + " of " +
                                std::to_string(record_.frames));
    }
    RecordedFrame f;
    f.index = index;
    f.t_start = record_.groundtruth[index].t;
    f.points = ReadPcd(ScanPath(dir_, index));
    return f;
}

}  // namespace spanbench::sim
