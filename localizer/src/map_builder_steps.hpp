// The steps of BuildPriorMap, each in its own file.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "spanbench/localizer/map_builder.hpp"

namespace spanbench::localizer {

/// Height of each point above the local ground (lowest point of the 3x3 cells around it).
std::vector<float> HeightAboveGround(const std::vector<Eigen::Vector3f>& points,
                                     const MapBuildConfig& config);

/// 2D footprint of towers (and trees): boxes around groups of filled columns.
class TowerMask {
  public:
    TowerMask(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& height,
              const MapBuildConfig& config);
    /// True inside a tower box, at most `height` (above ground) over the tower's top.
    bool Contains(float x, float y, float height) const;
    /// True when the straight XY segment a-b passes through a tower at `height`.
    bool Crosses(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float height) const;
    int towers() const { return static_cast<int>(boxes_.size()); }

  private:
    struct Box {
        Eigen::Vector4f xy;  ///< x_min, y_min, x_max, y_max [m]
        float top;           ///< height above ground [m], with the margin
    };
    std::vector<Box> boxes_;
};

/// 1 where a point is a wire candidate: high enough, outside towers, linear, near horizontal.
std::vector<std::uint8_t> WireCandidates(const std::vector<Eigen::Vector3f>& points,
                                         const std::vector<float>& height, const TowerMask& mask,
                                         const MapBuildConfig& config);

/// Candidate points grouped per conductor (one group per wire per span).
std::vector<std::vector<int>> ClusterWires(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<std::uint8_t>& candidate,
                                           const TowerMask& mask, const MapBuildConfig& config);

}  // namespace spanbench::localizer
