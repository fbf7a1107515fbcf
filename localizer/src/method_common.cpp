// Scan preparation shared by the methods.
#include "method_common.hpp"

namespace spanbench::localizer {

ScanConfig LoadScanConfig(config::Reader& r, const ScanConfig& defaults) {
    ScanConfig c = defaults;
    r.Optional("min_range_m", &c.min_range_m);
    r.Check(c.min_range_m >= 0.0, "min_range_m", ">= 0");
    r.Optional("max_range_m", &c.max_range_m);
    r.Check(c.max_range_m > c.min_range_m && c.max_range_m <= 500.0, "max_range_m",
            "in (min_range_m, 500]");
    r.Optional("voxel_m", &c.voxel_m);
    r.Check(c.voxel_m >= 0.0 && c.voxel_m <= 10.0, "voxel_m", "in [0, 10]");
    r.Optional("max_points", &c.max_points);
    r.Check(c.max_points >= 10 && c.max_points <= 60000, "max_points", "in [10, 60000]");
    r.Optional("min_points", &c.min_points);
    r.Check(c.min_points >= 1, "min_points", ">= 1");
    r.Finish();
    return c;
}

std::vector<Eigen::Vector3f> PrepareScan(const LidarFrame& frame, const MotionModel& motion,
                                         const ScanConfig& config) {
    const double duration = FrameDuration(frame);
    std::vector<Eigen::Vector3f> pts =
        motion.deskew() && duration > 0.0
            ? Deskew(frame, motion.Relative(frame.t_start, frame.t_start + duration), duration)
            : Positions(frame);
    pts = VoxelDownsample(CropRange(pts, config.min_range_m, config.max_range_m), config.voxel_m);
    if (static_cast<int>(pts.size()) > config.max_points) {
        std::vector<Eigen::Vector3f> thin;
        const double stride = double(pts.size()) / config.max_points;
        for (int i = 0; i < config.max_points; ++i) thin.push_back(pts[std::size_t(i * stride)]);
        pts.swap(thin);
    }
    return pts;
}

}  // namespace spanbench::localizer
