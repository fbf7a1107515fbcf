// Point-cloud helpers shared by the methods: deskewing, voxel downsampling, range cropping.
#include "spanbench/localizer/cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace spanbench::localizer {

double FrameDuration(const LidarFrame& frame) {
    double d = 0.0;
    for (const LidarPoint& p : frame.points) d = std::max(d, static_cast<double>(p.time_s));
    return d;
}

std::vector<Eigen::Vector3f> Positions(const LidarFrame& frame) {
    std::vector<Eigen::Vector3f> out;
    out.reserve(frame.points.size());
    for (const LidarPoint& p : frame.points) out.push_back(p.p);
    return out;
}

std::vector<Eigen::Vector3f> Deskew(const LidarFrame& frame, const Eigen::Isometry3d& T_start_end,
                                    double duration_s) {
    if (!(duration_s > 0.0)) return Positions(frame);
    const Eigen::Quaterniond q_id = Eigen::Quaterniond::Identity();
    const Eigen::Quaterniond q(T_start_end.rotation());
    const Eigen::Vector3d t = T_start_end.translation();
    std::vector<Eigen::Vector3f> out;
    out.reserve(frame.points.size());
    for (const LidarPoint& p : frame.points) {
        const double s = p.time_s / duration_s;
        const Eigen::Vector3d x = q_id.slerp(s, q) * p.p.cast<double>() + s * t;
        out.push_back(x.cast<float>());
    }
    return out;
}

std::vector<Eigen::Vector3f> VoxelDownsample(const std::vector<Eigen::Vector3f>& points,
                                             double voxel_m) {
    if (!(voxel_m > 0.0)) return points;
    std::unordered_set<std::uint64_t> seen;
    seen.reserve(points.size());
    std::vector<Eigen::Vector3f> out;
    for (const Eigen::Vector3f& p : points) {
        const auto k = [&](int i) {
            return static_cast<std::uint64_t>(
                       static_cast<std::int64_t>(std::floor(p[i] / voxel_m)) + (1 << 20)) &
                   0x1FFFFF;
        };
        const std::uint64_t key = k(0) | (k(1) << 21) | (k(2) << 42);
        if (seen.insert(key).second) out.push_back(p);
    }
    return out;
}

std::vector<Eigen::Vector3f> CropRange(const std::vector<Eigen::Vector3f>& points, double min_m,
                                       double max_m) {
    std::vector<Eigen::Vector3f> out;
    for (const Eigen::Vector3f& p : points) {
        const double r = p.norm();
        if (r >= min_m && r <= max_m && std::isfinite(r)) out.push_back(p);
    }
    return out;
}

}  // namespace spanbench::localizer
