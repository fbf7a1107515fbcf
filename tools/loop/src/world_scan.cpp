#include "spanbench/loop/world_scan.hpp"

#include <filesystem>

namespace spanbench::loop {

WorldScan MakeWorldScan(const sim::RecordedFrame& frame, const sim::FlightRecord& record) {
    WorldScan s;
    s.t_start = frame.t_start;
    s.T_world_lidar = record.groundtruth.empty()
                          ? Eigen::Isometry3d::Identity()
                          : io::InterpolatePose(record.groundtruth, frame.t_start);
    s.points = record.trajectory.empty() ? std::vector<Eigen::Vector3d>()
                                         : sim::ScanInWorld(frame, record.trajectory);
    const Eigen::Isometry3d T_lidar0_world = s.T_world_lidar.inverse();
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
        const sim::ScanPoint& p = frame.points[i];
        if (record.trajectory.empty())
            s.points.push_back(s.T_world_lidar * Eigen::Vector3d(p.x, p.y, p.z));
        s.points_lidar.push_back(T_lidar0_world * s.points[i]);
        s.labels.push_back(static_cast<worlds::Label>(p.label));
        s.intensity.push_back(p.intensity);
        s.ring.push_back(p.ring);
    }
    return s;
}

std::string MethodName(const std::string& tum_path) {
    const std::string stem = std::filesystem::path(tum_path).stem().string();
    const std::string prefix = "estimate_";
    return stem.rfind(prefix, 0) == 0 && stem.size() > prefix.size() ? stem.substr(prefix.size())
                                                                     : stem;
}

}  // namespace spanbench::loop
