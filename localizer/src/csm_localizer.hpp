// CSM (scan-to-scan odometry, roll/pitch held) and IMU-aided CSM (Sec. V's two baselines), and
// the paper's combined method: IMU-aided CSM every frame with secant-slope correction at key
// frames (Sec. V).
#pragma once

#include <deque>
#include <memory>

#include "method_common.hpp"
#include "spanbench/localizer/csm.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/secant.hpp"

namespace spanbench::localizer {

struct CsmLocalizerConfig {
    CsmConfig csm;
    MotionConfig motion;
    ScanConfig scan;
    bool imu_aided = false;       ///< imu_csm: gyro prediction + IMU roll/pitch
    int reference_scans = 1;      ///< previous scans in the likelihood grid
    double degraded_score = 0.2;  ///< normalized CSM score below this: kDegraded
    // secant (Sec. V): key frames every keyframe_distance_m travelled get the secant-slope
    // correction against the prior map's wires.
    bool secant = false;
    SecantConfig secant_config;
    double keyframe_distance_m = 10.0;
    ScanConfig secant_scan;  ///< the key-frame scan: full resolution, the sensor's whole range
};

/// `imu_aided` picks the defaults of csm (false) or imu_csm (true) before reading `reader`.
CsmLocalizerConfig LoadCsmLocalizerConfig(config::Reader& reader, bool imu_aided);
/// imu_csm's keys plus `secant:`, `secant_scan:` and `keyframe_distance_m`.
CsmLocalizerConfig LoadSecantLocalizerConfig(config::Reader& reader);

/// `map` (its wires) is needed, and must outlive the localizer, when config.secant is set.
std::unique_ptr<Localizer> MakeCsmLocalizer(const CsmLocalizerConfig& config,
                                            const LocalizerInit& init,
                                            const PriorMap* map = nullptr);

}  // namespace spanbench::localizer
