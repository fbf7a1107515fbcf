// Internal helpers for the two PCL translation units (ndt_aligner.cpp, gicp_aligner.cpp).
#pragma once

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <vector>

namespace spanbench::localizer::pclu {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

inline Cloud::Ptr ToPcl(const std::vector<Eigen::Vector3f>& pts) {
    Cloud::Ptr c(new Cloud);
    c->reserve(pts.size());
    for (const auto& p : pts) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    return c;
}

/// Fraction of scan points within `d` of a map point after applying T_map_scan.
inline double InlierRatio(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree,
                          const std::vector<Eigen::Vector3f>& scan,
                          const Eigen::Isometry3d& T_map_scan, double d) {
    if (scan.empty()) return 0.0;
    const Eigen::Isometry3f T = T_map_scan.cast<float>();
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    int inliers = 0;
    for (const auto& p : scan) {
        const Eigen::Vector3f q = T * p;
        if (tree.nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 1, idx, d2) > 0 &&
            d2[0] <= d * d) {
            ++inliers;
        }
    }
    return double(inliers) / scan.size();
}

}  // namespace spanbench::localizer::pclu
