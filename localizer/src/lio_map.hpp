// lio's view of the prior map: the map cloud downsampled once, a voxel hash for exact k-nearest
// queries within a radius, and FAST-LIO2's plane test on the k neighbours (Xu et al. 2022,
// Sec. IV-C: fit a plane to the 5 nearest map points, refuse it when one lies more than 0.1 m
// off). Eigen only: no PCL header here.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

/// Exact k nearest neighbours within a radius: points sorted by cubic cell, cells searched in
/// growing shells (Chebyshev rings) until no unvisited cell can hold a closer point.
class KnnHash {
  public:
    KnnHash(std::vector<Eigen::Vector3f> points, double cell_m);

    /// Up to k indices of the nearest points within max_distance_m of q, nearest first (ties
    /// by index); their squared distances in *d2. Returns how many were found.
    int Nearest(const Eigen::Vector3f& q, int k, double max_distance_m, std::vector<int>* idx,
                std::vector<float>* d2) const;

    const std::vector<Eigen::Vector3f>& points() const { return points_; }
    std::size_t size() const { return points_.size(); }

  private:
    std::uint64_t Key(int x, int y, int z) const;

    std::vector<Eigen::Vector3f> points_;  ///< sorted by cell
    double cell_;
    std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;
};

/// A plane n . p + d = 0 (|n| = 1) through k map points, and its noise.
struct MapPlane {
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    double d = 0.0;
    double variance = 0.0;  ///< [m^2] the fit's mean squared distance, unbiased
    bool line = false;      ///< the points lie on a line: the plane through it facing the query

    double Distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

/// FAST-LIO2's plane test on k >= 3 points: the least-squares plane (PCA: the normal is the
/// scatter's weakest axis), refused when any point lies farther than tolerance_m from it. Every
/// plane through a line passes that test: when the points lie within tolerance_m of one (a
/// wire's samples), the plane is the one through the line facing `query`, whose distance is the
/// query's distance from the line (a point-to-line residual in one dimension).
bool FitPlane(const std::vector<Eigen::Vector3d>& points, double tolerance_m,
              const Eigen::Vector3d& query, MapPlane* plane);

/// The map cloud lio registers to, built once per map.
class LioMap {
  public:
    LioMap(const PriorMap& map, const LioMatchConfig& config);
    /// Nearest-neighbour structure over an explicit cloud (tests).
    LioMap(std::vector<Eigen::Vector3f> cloud, const LioMatchConfig& config);

    /// The plane of the k map points nearest to p_world, when they pass the plane test.
    bool PlaneAt(const Eigen::Vector3d& p_world, MapPlane* plane) const;

    std::size_t size() const { return knn_.size(); }
    const std::vector<Eigen::Vector3f>& cloud() const { return knn_.points(); }

  private:
    LioMatchConfig config_;
    KnnHash knn_;
};

}  // namespace spanbench::localizer
