#include "render_flight.hpp"

#include <algorithm>
#include <filesystem>

namespace spanbench::cli {

WorldScan LoadWorldScan(const sim::FlightReader& flight, int index) {
    const sim::RecordedFrame frame = flight.Frame(index);
    const auto& gt = flight.groundtruth();
    const auto& dense = flight.trajectory();
    WorldScan s;
    s.t_start = frame.t_start;
    s.T_world_lidar =
        gt.empty() ? Eigen::Isometry3d::Identity() : io::InterpolatePose(gt, frame.t_start);
    const bool deskew = dense.size() >= 2;
    const Eigen::Isometry3d T_x0_inv = deskew ? io::InterpolatePose(dense, frame.t_start).inverse()
                                              : Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d T_lidar0_world = s.T_world_lidar.inverse();
    s.points.reserve(frame.points.size());
    for (const sim::ScanPoint& p : frame.points) {
        const Eigen::Vector3d local(p.x, p.y, p.z);
        const Eigen::Isometry3d T_world_lidar_t =
            deskew ? io::InterpolatePose(dense, frame.t_start + p.time) * T_x0_inv * s.T_world_lidar
                   : s.T_world_lidar;
        s.points.push_back(T_world_lidar_t * local);
        s.points_lidar.push_back(T_lidar0_world * s.points.back());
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

}  // namespace spanbench::cli
