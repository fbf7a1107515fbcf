// The scan-to-scan CSM frame loop behind csm and imu_csm (Sec. V's two baselines), with an
// optional key-frame correction after each match (secant, Sec. V).
#pragma once

#include <memory>
#include <string>

#include "method_common.hpp"
#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {

/// What the loop runs on: the fields csm and imu_csm share, and which of the two it is.
struct CsmLoopConfig {
    std::string name;
    bool imu_aided = false;  ///< search centre's roll/pitch from the IMU attitude
    CsmConfig csm;
    MotionConfig motion;
    ScanConfig scan;
    int reference_scans = 1;
    double degraded_score = 0.2;
    IntegrityConfig integrity;
};

/// `config` is a CsmLocalizerConfig or an ImuCsmLocalizerConfig (or derived).
template <class MethodFields>
CsmLoopConfig CsmLoopOf(const MethodFields& config, std::string name, bool imu_aided) {
    return {std::move(name),       imu_aided,       config.csm,
            config.motion,         config.scan,     config.reference_scans,
            config.degraded_score, config.integrity};
}

/// Runs after the CSM match of every frame but the first, unless the frame is lost.
class KeyframeCorrection {
  public:
    virtual ~KeyframeCorrection() = default;
    /// Corrects `r.T_map_lidar` when this is a key frame; true when it did (the scan-to-scan
    /// reference then restarts from the corrected pose). `motion` has not seen this frame's
    /// pose yet.
    virtual bool Apply(const LidarFrame& frame, const MotionModel& motion, FrameResult& r) = 0;
    /// After Apply returned true: the correction measured the yaw (it has an absolute heading).
    virtual bool measured_yaw() const { return false; }
};

std::unique_ptr<Localizer> MakeCsmLoop(const CsmLoopConfig& config, const LocalizerInit& init,
                                       std::unique_ptr<KeyframeCorrection> keyframes = nullptr);

}  // namespace spanbench::localizer
