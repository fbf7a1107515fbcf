#include "spanbench/loop/frames.hpp"

#include <algorithm>

#include "spanbench/loop/errors.hpp"

namespace spanbench::loop {

localizer::LidarFrame ToLidarFrame(const sim::RecordedFrame& f) {
    localizer::LidarFrame out;
    out.t_start = f.t_start;
    out.points.reserve(f.points.size());
    for (const sim::ScanPoint& p : f.points) {
        localizer::LidarPoint q;
        q.p = Eigen::Vector3f(p.x, p.y, p.z);
        q.intensity = p.intensity;
        q.ring = p.ring;
        q.time_s = p.time;
        out.points.push_back(q);
    }
    return out;
}

std::vector<localizer::ImuSample> ImuSince(const sim::FlightRecord& record, int k) {
    const double period = record.scan_period_s;
    const auto& gt = record.groundtruth;
    const double t1 = gt[k].t + period;
    const double t0 = k > 0 ? gt[k - 1].t + period : -1e300;
    const auto& imu = record.imu;  // sorted by time
    auto it = std::upper_bound(imu.begin(), imu.end(), t0,
                               [](double t, const sim::ImuRecord& r) { return t < r.t; });
    std::vector<localizer::ImuSample> out;
    for (; it != imu.end() && it->t <= t1; ++it) out.push_back({it->t, it->gyro, it->accel});
    return out;
}

localizer::LocalizerInit LocalizerInitOf(const sim::FlightRecord& record) {
    const auto& gt = record.groundtruth;
    if (gt.empty()) throw InputError("the flight has no frames");
    localizer::LocalizerInit init;
    init.T_map_lidar0 = gt.front().T;
    init.t0 = gt.front().t;
    if (gt.size() > 1 && gt[1].t > gt[0].t) {
        init.v_map0 = (gt[1].T.translation() - gt[0].T.translation()) / (gt[1].t - gt[0].t);
    }
    init.T_imu_lidar = record.T_body_imu.inverse() * record.T_body_lidar;
    return init;  // a start hold is for the methods to find in the IMU data
}

}  // namespace spanbench::loop
