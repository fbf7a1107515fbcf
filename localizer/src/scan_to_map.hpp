// Scan-to-map baselines against the prior map's cloud: PCL NDT and GICP, each with IMU or
// constant-velocity prediction as hdl_localization does. PCL stays inside the aligner .cpp files.
#pragma once

#include <memory>
#include <vector>

#include "method_common.hpp"
#include "spanbench/localizer/config.hpp"

namespace spanbench::localizer {

struct AlignResult {
    Eigen::Isometry3d T_map_scan = Eigen::Isometry3d::Identity();
    bool converged = false;
    int iterations = 0;
    double inlier_ratio = 0.0;
};

class Aligner {
  public:
    virtual ~Aligner() = default;
    virtual AlignResult Align(const std::vector<Eigen::Vector3f>& scan,
                              const Eigen::Isometry3d& guess) = 0;
};

std::unique_ptr<Aligner> MakeNdtAligner(const NdtLocalizerConfig& c,
                                        const std::vector<Eigen::Vector3f>& map_cloud);
std::unique_ptr<Aligner> MakeGicpAligner(const GicpLocalizerConfig& c,
                                         const std::vector<Eigen::Vector3f>& map_cloud);

}  // namespace spanbench::localizer
