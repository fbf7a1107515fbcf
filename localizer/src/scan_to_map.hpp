// Scan-to-map baselines against the prior map's cloud: PCL NDT and GICP, each with IMU or
// constant-velocity prediction as hdl_localization does. PCL stays inside the aligner .cpp files.
#pragma once

#include <memory>
#include <string>

#include "method_common.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {

struct NdtParams {
    double resolution_m = 2.0;  ///< NDT cell size
    double step_size_m = 0.1;   ///< More-Thuente maximum step
    double epsilon = 1e-4;      ///< transformation epsilon (0.01 stops PCL 1.13 after one step)
    int max_iterations = 30;
};

struct GicpParams {
    double max_correspondence_m = 2.0;
    int k_correspondences = 20;  ///< neighbours for each point's covariance
    double epsilon = 1e-4;
    int max_iterations = 30;
};

struct ScanToMapConfig {
    std::string method = "ndt";  ///< "ndt" or "gicp"
    NdtParams ndt;
    GicpParams gicp;
    MotionConfig motion;
    ScanConfig scan;
    double map_voxel_m = 0.5;            ///< target cloud downsampling
    double wire_spacing_m = 0.5;         ///< wire curves sampled into the target cloud
    double inlier_distance_m = 1.0;      ///< for the score: fraction of scan points this close
    double degraded_inlier_ratio = 0.3;  ///< below: kDegraded
};

ScanToMapConfig LoadScanToMapConfig(config::Reader& reader, const std::string& method);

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

std::unique_ptr<Aligner> MakeNdtAligner(const ScanToMapConfig& c,
                                        const std::vector<Eigen::Vector3f>& map_cloud);
std::unique_ptr<Aligner> MakeGicpAligner(const ScanToMapConfig& c,
                                         const std::vector<Eigen::Vector3f>& map_cloud);

std::unique_ptr<Localizer> MakeScanToMapLocalizer(const ScanToMapConfig& config,
                                                  const PriorMap& map, const LocalizerInit& init);

}  // namespace spanbench::localizer
