// secant, the paper's combined method (Sec. V): the imu_csm frame loop, and at key frames the
// secant-slope correction of the scan's wires against the prior map's (Sec. IV).
#include <Eigen/Geometry>

#include "csm_localizer.hpp"
#include "methods.hpp"

namespace spanbench::localizer {
namespace {

// Once keyframe_distance_m has been travelled since the last correction, the wires' secants in
// this scan correct the CSM pose (Sec. IV), and scan-to-scan matching restarts from the
// corrected pose. Frames without a usable wire wait for the next one.
class SecantKeyframes : public KeyframeCorrection {
  public:
    SecantKeyframes(const SecantLocalizerConfig& config, const PriorMap& map,
                    const LocalizerInit& init)
        : config_(config), map_(map), last_keyframe_(init.T_map_lidar0.translation()) {}

    bool Apply(const LidarFrame& frame, const MotionModel& motion, FrameResult& r) override {
        if ((r.T_map_lidar.translation() - last_keyframe_).norm() < config_.keyframe_distance_m) {
            return false;
        }
        const SecantCorrection c =
            EstimateSecantCorrection(map_, ScanInMap(frame, motion, r.T_map_lidar),
                                     r.T_map_lidar.translation(), config_.secant);
        if (!c.ok) return false;
        r.T_map_lidar.linear() =
            Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()) * r.T_map_lidar.linear();
        r.T_map_lidar.translation() += c.translation;
        r.iterations += 1;
        last_keyframe_ = r.T_map_lidar.translation();
        return true;
    }

  private:
    // The key-frame scan (full resolution) placed in the map by the CSM pose, IMU-levelled.
    std::vector<Eigen::Vector3d> ScanInMap(const LidarFrame& frame, const MotionModel& motion,
                                           const Eigen::Isometry3d& T_map_lidar) const {
        std::vector<Eigen::Vector3d> in_map;
        for (const auto& p : PrepareScan(frame, motion, config_.secant_scan)) {
            in_map.push_back(T_map_lidar * p.cast<double>());
        }
        return in_map;
    }

    SecantLocalizerConfig config_;
    const PriorMap& map_;
    Eigen::Vector3d last_keyframe_;
};

}  // namespace

std::unique_ptr<Localizer> MakeSecantLocalizer(const SecantLocalizerConfig& config,
                                               const PriorMap& map, const LocalizerInit& init) {
    return MakeCsmLoop(CsmLoopOf(config, "secant", true), init,
                       std::make_unique<SecantKeyframes>(config, map, init));
}

}  // namespace spanbench::localizer
