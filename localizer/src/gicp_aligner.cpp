// pcl::GeneralizedIterativeClosestPoint against the prior map cloud.
#include <pcl/registration/gicp.h>

#include "pcl_util.hpp"
#include "scan_to_map.hpp"

namespace spanbench::localizer {
namespace {

class GicpAligner : public Aligner {
  public:
    GicpAligner(const ScanToMapConfig& c, const std::vector<Eigen::Vector3f>& map_cloud)
        : inlier_distance_(c.inlier_distance_m), target_(pclu::ToPcl(map_cloud)) {
        gicp_.setMaxCorrespondenceDistance(c.gicp.max_correspondence_m);
        gicp_.setCorrespondenceRandomness(c.gicp.k_correspondences);
        gicp_.setTransformationEpsilon(c.gicp.epsilon);
        gicp_.setMaximumIterations(c.gicp.max_iterations);
        gicp_.setInputTarget(target_);
        tree_.setInputCloud(target_);
    }

    AlignResult Align(const std::vector<Eigen::Vector3f>& scan,
                      const Eigen::Isometry3d& guess) override {
        gicp_.setInputSource(pclu::ToPcl(scan));
        pclu::Cloud aligned;
        gicp_.align(aligned, guess.matrix().cast<float>());
        AlignResult r;
        r.converged = gicp_.hasConverged();
        r.iterations = gicp_.nr_iterations_;
        r.T_map_scan.matrix() = gicp_.getFinalTransformation().cast<double>();
        r.T_map_scan.linear() =
            Eigen::Quaterniond(r.T_map_scan.linear()).normalized().toRotationMatrix();
        r.inlier_ratio = pclu::InlierRatio(tree_, scan, r.T_map_scan, inlier_distance_);
        return r;
    }

  private:
    // nr_iterations_ is protected in pcl::Registration; expose it for the result.
    struct Gicp : pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
        using pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>::nr_iterations_;
    };
    double inlier_distance_;
    pclu::Cloud::Ptr target_;
    Gicp gicp_;
    pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

}  // namespace

std::unique_ptr<Aligner> MakeGicpAligner(const ScanToMapConfig& c,
                                         const std::vector<Eigen::Vector3f>& map_cloud) {
    return std::make_unique<GicpAligner>(c, map_cloud);
}

}  // namespace spanbench::localizer
