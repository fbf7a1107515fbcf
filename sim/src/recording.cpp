// FlightReader, the text files of a recording (imu.csv), the stored precision of poses and IMU
// samples, and the one scan-in-world function.
#include "spanbench/sim/recording.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/sim/lidar_config.hpp"

namespace spanbench::sim {

namespace {

std::string FormatImuLine(const ImuRecord& r) {
    char line[256];
    std::snprintf(line, sizeof(line), "%.9f,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", r.t, r.gyro.x(),
                  r.gyro.y(), r.gyro.z(), r.accel.x(), r.accel.y(), r.accel.z());
    return line;
}

// One imu.csv data line: exactly 7 finite comma-separated numbers; `why` says what is wrong.
bool ParseImuLine(std::string line, ImuRecord& r, std::string* why = nullptr) {
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    double v[7];
    std::size_t start = 0;
    for (int i = 0; i < 7; ++i) {
        const std::size_t comma = line.find(',', start);
        if ((comma == std::string::npos) != (i == 6)) {
            if (why) *why = "expected 7 comma-separated numbers 't,gx,gy,gz,ax,ay,az'";
            return false;
        }
        const std::string cell =
            line.substr(start, comma == std::string::npos ? comma : comma - start);
        char* end = nullptr;
        v[i] = std::strtod(cell.c_str(), &end);
        if (cell.empty() || *end != '\0' || !std::isfinite(v[i])) {
            if (why)
                *why = "column " + std::to_string(i + 1) + " '" + cell.substr(0, 30) +
                       "' is not a finite number";
            return false;
        }
        start = comma + 1;
    }
    r.t = v[0];
    r.gyro = Eigen::Vector3d(v[1], v[2], v[3]);
    r.accel = Eigen::Vector3d(v[4], v[5], v[6]);
    return true;
}

constexpr const char* kImuHeader = "t,gx,gy,gz,ax,ay,az";

// A mount transform of meta.yaml, `section.key` with both its fields: the recorder always
// writes them, so a missing one is a damaged file, not an identity mount.
Eigen::Isometry3d ReadMount(config::Reader& meta, const std::string& section,
                            const std::string& key) {
    const std::string what = "missing required value (the " + section + "'s mount " + key + ")";
    if (!meta.Has(section)) meta.Fail(section, what);
    config::Reader s = meta.Child(section);
    if (!s.Has(key)) s.Fail(key, what);
    config::Reader pose = s.Child(key);
    for (const char* field : {"translation_m", "rpy_deg"}) {
        if (!pose.Has(field)) pose.Fail(field, "missing required value");
    }
    return ReadPose(pose);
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
        out << kImuHeader << "\n";
        for (const ImuRecord& r : records) out << FormatImuLine(r);
    });
}

std::vector<ImuRecord> ParseImuCsv(const std::string& text, const std::string& name) {
    std::istringstream in(text);
    std::vector<ImuRecord> out;
    std::string line, why;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (n == 1) {
            if (line != kImuHeader)
                throw io::DataError(name, 1, std::string("expected the header ") + kImuHeader);
            continue;
        }
        if (line.empty()) continue;
        ImuRecord r;
        if (!ParseImuLine(line, r, &why)) throw io::DataError(name, n, why);
        if (!out.empty() && !(r.t > out.back().t)) {
            throw io::DataError(name, n,
                                "t " + std::to_string(r.t) + " does not increase (previous " +
                                    std::to_string(out.back().t) + ")");
        }
        out.push_back(r);
    }
    if (out.empty()) throw io::DataError(name, 0, "no IMU samples");
    return out;
}

std::vector<ImuRecord> ReadImuCsv(const std::string& path) {
    return ParseImuCsv(io::ReadFileBytes(path, std::uintmax_t(1) << 31), path);
}

void ReadFlightSetup(const YAML::Node& meta, const std::string& path, FlightRecord& record) {
    try {
        config::Reader r(meta, path);
        r.Required("frames", &record.frames);
        r.Check(record.frames >= 0, "frames", ">= 0");
        r.Required("scan_period_s", &record.scan_period_s);
        r.Check(record.scan_period_s > 0.0, "scan_period_s", "> 0");
        config::Reader world = r.Child("world");
        world.Required("dir", &record.world_dir);
        record.T_body_lidar = ReadMount(r, "sensor", "T_body_lidar");
        record.T_body_imu = ReadMount(r, "imu", "T_body_imu");
        record.wire_gaps.clear();
        for (config::Reader& g : r.ChildList("wire_gaps")) {
            worlds::WireSection w;
            g.Required("wire", &w.wire);
            g.Check(w.wire >= 0, "wire", ">= 0");
            g.Required("begin_m", &w.s_begin_m);
            g.Required("end_m", &w.s_end_m);
            g.Check(w.s_end_m >= w.s_begin_m && w.s_begin_m >= 0.0, "end_m", ">= begin_m >= 0");
            g.Finish();
            record.wire_gaps.push_back(w);
        }
    } catch (const YAML::Exception& e) {
        throw io::DataError(path, 0, e.what());
    }
}

FlightReader::FlightReader(const std::string& dir) : dir_(dir) {
    namespace fs = std::filesystem;
    const std::string meta_path = (fs::path(dir) / "meta.yaml").string();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw io::DataError(dir, 0, "not a directory");
    if (!fs::exists(meta_path, ec)) {
        throw io::DataError(dir, 0, "not a complete recording (no meta.yaml)");
    }
    config::Reader meta = config::Reader::FromFile(meta_path);
    bool complete = false;
    if (meta.Has("complete")) meta.Optional("complete", &complete);
    if (!complete) meta.Fail("complete", "the recording is not complete (complete: true missing)");
    ReadFlightSetup(meta.node(), meta_path, record_);
    if (record_.frames < 1) meta.Fail("frames", "a recording has at least one frame");
    const fs::path d(dir);
    record_.groundtruth = io::ReadTum((d / "groundtruth.tum").string());
    record_.trajectory = io::ReadTum((d / "trajectory.tum").string());
    record_.imu = ReadImuCsv((d / "imu.csv").string());
    if (static_cast<int>(record_.groundtruth.size()) != record_.frames) {
        throw io::DataError((d / "groundtruth.tum").string(), 0,
                            std::to_string(record_.groundtruth.size()) + " poses for the " +
                                std::to_string(record_.frames) + " frames of meta.yaml");
    }
    for (int i = 0; i < record_.frames; ++i) {  // a missing scan now, not minutes into a run
        if (!fs::is_regular_file(ScanPath(dir, i), ec)) {
            throw io::DataError(ScanPath(dir, i), 0, "missing (or not a file)");
        }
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
