#include "render_flight.hpp"

#include <algorithm>
#include <filesystem>

namespace spanbench::cli {

Eigen::Isometry3d InterpolatePose(const std::vector<io::StampedPose>& poses, double t) {
    auto before = [](const io::StampedPose& p, double x) { return p.t < x; };
    const auto hi = std::lower_bound(poses.begin(), poses.end(), t, before);
    if (hi == poses.begin()) return poses.front().T;
    if (hi == poses.end()) return poses.back().T;
    const auto lo = std::prev(hi);
    const double span = hi->t - lo->t;
    const double f = span > 0.0 ? (t - lo->t) / span : 0.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = (1.0 - f) * lo->T.translation() + f * hi->T.translation();
    const Eigen::Quaterniond a(lo->T.linear()), b(hi->T.linear());
    T.linear() = a.slerp(f, b).toRotationMatrix();
    return T;
}

WorldScan LoadWorldScan(const sim::FlightReader& flight, int index) {
    const sim::RecordedFrame frame = flight.Frame(index);
    const auto& gt = flight.groundtruth();
    const auto& dense = flight.trajectory();
    WorldScan s;
    s.t_start = frame.t_start;
    s.T_world_lidar =
        gt.empty() ? Eigen::Isometry3d::Identity() : InterpolatePose(gt, frame.t_start);
    const bool deskew = dense.size() >= 2;
    const Eigen::Isometry3d T_x0_inv =
        deskew ? InterpolatePose(dense, frame.t_start).inverse() : Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d T_lidar0_world = s.T_world_lidar.inverse();
    s.points.reserve(frame.points.size());
    for (const sim::ScanPoint& p : frame.points) {
        const Eigen::Vector3d local(p.x, p.y, p.z);
        const Eigen::Isometry3d T_world_lidar_t =
            deskew ? InterpolatePose(dense, frame.t_start + p.time) * T_x0_inv * s.T_world_lidar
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
