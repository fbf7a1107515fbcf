// pcl::NormalDistributionsTransform against the prior map cloud (the hdl_localization baseline).
#include <pcl/registration/ndt.h>

#include "pcl_util.hpp"
#include "scan_to_map.hpp"

namespace spanbench::localizer {

std::unique_ptr<Aligner> MakeNdtAligner(const NdtLocalizerConfig& c,
                                        const std::vector<Eigen::Vector3f>& map_cloud) {
    using Ndt = pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>;
    return std::make_unique<pclu::RegistrationAligner<Ndt>>(
        c.inlier_distance_m, map_cloud, [&c](Ndt& ndt) {
            ndt.setResolution(static_cast<float>(c.ndt.resolution_m));
            ndt.setStepSize(c.ndt.step_size_m);
            ndt.setTransformationEpsilon(c.ndt.epsilon);
            ndt.setMaximumIterations(c.ndt.max_iterations);
        });
}

}  // namespace spanbench::localizer
