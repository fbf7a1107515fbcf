// secant, the paper's combined method (Sec. V): the imu_csm frame loop, and at key frames the
// secant-slope correction of the scan's wires against the prior map's (Sec. IV).
#include <Eigen/Geometry>

#include "csm_localizer.hpp"
#include "methods.hpp"
#include "secant_towers.hpp"

namespace spanbench::localizer {
namespace {

// Once keyframe_distance_m has been travelled since the last key frame tried (accepted or
// not), the wires' secants in this scan correct the CSM pose (Sec. IV), and scan-to-scan
// matching restarts from the corrected pose. Key frames wait while the sensor is within
// tower_clearance_m of a tower (a wire end with the tower's body below it in the map).
class SecantKeyframes : public KeyframeCorrection {
  public:
    SecantKeyframes(const SecantLocalizerConfig& config, const PriorMap& map,
                    const LocalizerInit& init)
        : config_(config),
          map_(map),
          towers_(TowerWireEnds(map, config.tower_steel_radius_m, config.tower_steel_depth_m,
                                config.tower_steel_min_points)),
          last_keyframe_(init.T_map_lidar0.translation()) {}

    bool Apply(const LidarFrame& frame, const MotionModel& motion, FrameResult& r) override {
        const Eigen::Vector3d position = r.T_map_lidar.translation();
        if ((position - last_keyframe_).norm() < config_.keyframe_distance_m ||
            NearTower(position)) {
            return false;
        }
        last_keyframe_ = position;
        const SecantCorrection c = EstimateSecantCorrection(
            map_, ScanInMap(frame, motion, r.T_map_lidar), position, config_.secant);
        if (!c.ok) return false;
        measured_yaw_ = c.yaw_ok;
        r.T_map_lidar.linear() =
            Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()) * r.T_map_lidar.linear();
        r.T_map_lidar.translation() += c.translation;
        r.iterations += 1;
        last_keyframe_ = r.T_map_lidar.translation();
        return true;
    }

    bool measured_yaw() const override { return measured_yaw_; }

  private:
    bool NearTower(const Eigen::Vector3d& p) const {
        for (const Eigen::Vector2d& t : towers_) {
            if ((t - p.head<2>()).norm() < config_.tower_clearance_m) return true;
        }
        return false;
    }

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
    std::vector<Eigen::Vector2d> towers_;  ///< wire ends on a tower, horizontal
    Eigen::Vector3d last_keyframe_;
    bool measured_yaw_ = false;
};

}  // namespace

std::unique_ptr<Localizer> MakeSecantLocalizer(const SecantLocalizerConfig& config,
                                               const PriorMap& map, const LocalizerInit& init) {
    return MakeCsmLoop(CsmLoopOf(config, "secant", true), init,
                       std::make_unique<SecantKeyframes>(config, map, init));
}

}  // namespace spanbench::localizer
