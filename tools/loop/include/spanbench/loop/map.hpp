// The prior map from a mapping flight: the scans placed in the world with the ground truth at
// each point's time plus a per-frame pose noise (standing in for the paper's SLAM-built map),
// the map built (Sec. III), and scored against the world (wire/tower separation, wires against
// the exact catenaries). The localizer never sees the ground truth; this side scores it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

struct MapOptions {
    localizer::MapBuildConfig build;
    double noise_m = 0.02;    ///< σ of the mapping poses' translation noise
    double noise_deg = 0.05;  ///< σ of their rotation noise
    std::uint64_t seed = 1;   ///< of the pose noise
    int max_frames = -1;      ///< frames of the mapping flight used (-1: all)
    std::function<void(int done, int total)> progress;
};

/// Reconstructed wires against the world's exact catenaries.
struct WireTruthReport {
    int matched = 0;               ///< reconstructed wires matched to a true wire
    int matched_shield = 0;        ///< of them, shield wires
    int unmatched = 0;             ///< fragments: reconstructed wires no true wire explains
    double fit_error_max_m = 0.0;  ///< largest stored fit error S
    double error_mean_m = 0.0, error_max_m = 0.0;  ///< curve vs truth over the fitted range
    int bridged_sections = 0;  ///< stretches >= 5 m of the fitted range without wire points
    double bridged_length_m = 0.0;
    double bridged_error_mean_m = 0.0, bridged_error_max_m = 0.0;
};

/// map_stats.json.
struct MapStats {
    std::size_t points = 0;
    int frames = 0;
    std::size_t wires = 0;
    int bytes_per_wire_max = 0;
    std::size_t raw_wire_cloud_bytes = 0;
    std::size_t wire_points = 0, true_wire_points = 0, tower_points = 0;
    std::size_t wire_cloud_points = 0;  ///< the stored raw wire cloud (`full` only), voxelized
    localizer::MapContent content = localizer::MapContent::kFull;
    std::size_t tower_boxes = 0;
    int rejected_fragments = 0;  ///< fitted clusters that do not hang tower to tower
    localizer::SeparationScore separation;
    WireTruthReport reconstruction;  ///< all zero without a world
    double noise_m = 0.0, noise_deg = 0.0;
    std::uint64_t seed = 0;
    /// The corridor stretch the mapping flight covered (chainage of its ground truth) [m].
    std::pair<double, double> chainage_m{0.0, 0.0};
};

struct MapResult {
    localizer::PriorMap map;
    MapStats stats;
};

/// Consumes the frames of `mapping` (up to options.max_frames). `world` (may be null) scores
/// the reconstruction.
MapResult BuildMap(sim::FrameSource& mapping, const worlds::World* world,
                   const MapOptions& options);

/// The stretch of the corridor a flight covers: the chainage range of its poses [m].
std::pair<double, double> ChainageRange(const worlds::World& world,
                                        const std::vector<io::StampedPose>& poses);

/// map.yaml, towers.pcd and map_stats.json into `dir`.
void SaveMapResult(const MapResult& result, const std::string& dir);
std::string MapStatsJson(const MapStats& stats);

WireTruthReport CompareWithWorld(const localizer::MapBuildResult& map,
                                 const std::vector<Eigen::Vector3f>& points,
                                 const worlds::World& world);

}  // namespace spanbench::loop
