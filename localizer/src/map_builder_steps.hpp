// The steps of BuildPriorMap, each in its own file.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <unordered_set>
#include <vector>

#include "spanbench/localizer/map_builder.hpp"
#include "spatial_hash.hpp"

namespace spanbench::localizer {

/// The shape of a point's neighbourhood: too few neighbours (an outlier return), linear and
/// near horizontal (a wire), or any other surface or structure.
enum PointShape : std::uint8_t { kIsolated = 0, kWireLike = 1, kSurface = 2 };
class ShapeOf {
  public:
    ShapeOf(const std::vector<Eigen::Vector3f>& points, const MapBuildConfig& config);
    /// PCA of the stored points within neighbour_radius_m of p.
    std::uint8_t operator()(const Eigen::Vector3f& p) const;

  private:
    SpatialHash hash_;
    const MapBuildConfig& c_;
};

/// Height of each point above the local ground: the lowest kSurface point in the 3x3 cells
/// around it (of the lowest 32 points of a cell). +infinity where there is none (the ground
/// lies beyond the sensor's reach under high wires: neither a wire nor a stray return is the
/// ground).
std::vector<float> HeightAboveGround(const std::vector<Eigen::Vector3f>& points,
                                     const ShapeOf& shape_of, const MapBuildConfig& config);

/// The lowest point of each cell_m x cell_m cell (xy); HeightOver(p) is p's height over the
/// lowest point of the 3 x 3 cells around it (0 for the lowest itself).
class LowestAround {
  public:
    LowestAround(const std::vector<Eigen::Vector3f>& points, double cell_m);
    float HeightOver(const Eigen::Vector3f& p) const;

  private:
    double cell_m_;
    std::map<std::pair<int, int>, float> lowest_;
};

/// 2D footprint of towers (and trees): boxes around groups of filled columns over a seen
/// ground.
class TowerMask {
  public:
    /// A column counts as structure by its points that are not wire-like (`shape_of`): stacked
    /// conductors fill no column, however their heights fall on the bins.
    TowerMask(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& height,
              const ShapeOf& shape_of, const MapBuildConfig& config);
    /// True inside a tower box, at most `height` (above ground) over the tower's top.
    bool Contains(float x, float y, float height) const;
    /// True when the straight XY segment a-b passes through a tower at `height`.
    bool Crosses(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float height) const;
    int towers() const { return static_cast<int>(boxes_.size()); }
    /// Each box in world coordinates: footprint with the margin, from ground to highest point.
    std::vector<TowerBox> Boxes() const;

  private:
    void MergeTouching();
    struct Box {
        Eigen::Vector4f xy;  ///< x_min, y_min, x_max, y_max [m]
        float top;           ///< height above ground [m], with the margin
        Eigen::Vector2f z;   ///< lowest ground and highest point, world [m]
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

/// The sub-conductors of a bundle clustered as one group, each its own group (one group when
/// the cross-section shows one conductor).
std::vector<std::vector<int>> SplitBundle(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<int>& group, const WireModel& wire,
                                          const MapBuildConfig& config);

/// `group` without the ends that are insulator strings, not conductor: from each end of the
/// fitted `wire`, up to config.string_max_m along it, the 0.5 m stretches whose points' height
/// about the fit spreads (RMS) beyond config.string_min_spread_m, and everything outward of
/// them (wire_trim.cpp).
std::vector<int> TrimStringEnds(const std::vector<Eigen::Vector3f>& points,
                                const std::vector<int>& group, const WireModel& wire,
                                const MapBuildConfig& config);

/// Sec. III's physics of a conductor for a fitted wire: it hangs from a tower (a box rising
/// above its end, in line with it), covers at least `min_span_fraction` of the span (tower to
/// tower; to the wire's far end when the far tower is outside the data), and its catenary
/// parameter a = 1 / z'' (Eq. (3) in u: z'' = 8 alpha_2 / L^2) lies within span / (8 sag) for
/// the allowed sag ratios. Returns the box index at each end (-1: none), or {-1, -1}.
std::pair<int, int> SpannedTowers(const WireModel& wire, const std::vector<TowerBox>& boxes,
                                  const MapBuildConfig& config);

}  // namespace spanbench::localizer
