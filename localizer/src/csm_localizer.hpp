// CSM (scan-to-scan odometry, roll/pitch held) and IMU-aided CSM (Sec. V's two baselines).
#pragma once

#include <deque>
#include <memory>

#include "method_common.hpp"
#include "spanbench/localizer/csm.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {

struct CsmLocalizerConfig {
    CsmConfig csm;
    MotionConfig motion;
    ScanConfig scan;
    bool imu_aided = false;       ///< imu_csm: gyro prediction + IMU roll/pitch
    int reference_scans = 1;      ///< previous scans in the likelihood grid
    double degraded_score = 0.2;  ///< normalized CSM score below this: kDegraded
};

/// `imu_aided` picks the defaults of csm (false) or imu_csm (true) before reading `reader`.
CsmLocalizerConfig LoadCsmLocalizerConfig(config::Reader& reader, bool imu_aided);

std::unique_ptr<Localizer> MakeCsmLocalizer(const CsmLocalizerConfig& config,
                                            const LocalizerInit& init);

}  // namespace spanbench::localizer
