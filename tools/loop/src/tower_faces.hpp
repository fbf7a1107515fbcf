// Tower and insulator faces of the true mesh in a spatial hash: the true face normal of a
// tower return (the bound's measurement model and the map's tower error, map_truth.cpp); the
// same for the trees' faces.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

class TowerFaces {
  public:
    /// Tower and insulator faces, or (`vegetation`) the trees' faces.
    explicit TowerFaces(const worlds::Mesh& mesh, bool vegetation = false);
    /// The face whose plane is nearest to w (within `max_d`, w's projection inside the face's
    /// bounding box + 5 cm): its unit normal, a point on it, and its tower instance; -1 if none.
    int Nearest(const Eigen::Vector3d& w, double max_d, Eigen::Vector3d* normal,
                Eigen::Vector3d* on_face = nullptr) const;

  private:
    static std::int64_t Key(int x, int y, int z);
    const worlds::Mesh& mesh_;
    double cell_ = 2.0;
    std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace spanbench::loop
