// pcl::NormalDistributionsTransform against the prior map cloud (the hdl_localization baseline).
#include <pcl/registration/ndt.h>

#include "pcl_util.hpp"
#include "scan_to_map.hpp"

namespace spanbench::localizer {
namespace {

class NdtAligner : public Aligner {
  public:
    NdtAligner(const ScanToMapConfig& c, const std::vector<Eigen::Vector3f>& map_cloud)
        : inlier_distance_(c.inlier_distance_m), target_(pclu::ToPcl(map_cloud)) {
        ndt_.setResolution(static_cast<float>(c.ndt.resolution_m));
        ndt_.setStepSize(c.ndt.step_size_m);
        ndt_.setTransformationEpsilon(c.ndt.epsilon);
        ndt_.setMaximumIterations(c.ndt.max_iterations);
        ndt_.setInputTarget(target_);
        tree_.setInputCloud(target_);
    }

    AlignResult Align(const std::vector<Eigen::Vector3f>& scan,
                      const Eigen::Isometry3d& guess) override {
        ndt_.setInputSource(pclu::ToPcl(scan));
        pclu::Cloud aligned;
        ndt_.align(aligned, guess.matrix().cast<float>());
        AlignResult r;
        r.converged = ndt_.hasConverged();
        r.iterations = ndt_.getFinalNumIteration();
        r.T_map_scan.matrix() = ndt_.getFinalTransformation().cast<double>();
        // Re-orthonormalize the float result.
        r.T_map_scan.linear() =
            Eigen::Quaterniond(r.T_map_scan.linear()).normalized().toRotationMatrix();
        r.inlier_ratio = pclu::InlierRatio(tree_, scan, r.T_map_scan, inlier_distance_);
        return r;
    }

  private:
    double inlier_distance_;
    pclu::Cloud::Ptr target_;
    pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt_;
    pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

}  // namespace

std::unique_ptr<Aligner> MakeNdtAligner(const ScanToMapConfig& c,
                                        const std::vector<Eigen::Vector3f>& map_cloud) {
    return std::make_unique<NdtAligner>(c, map_cloud);
}

}  // namespace spanbench::localizer
