// Scoring a built prior map against the world's exact catenaries (tools side: the localizer
// never sees ground truth).
#pragma once

#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::cli {

struct WireTruthReport {
    int matched = 0;                               ///< reconstructed wires matched to a true wire
    double fit_error_max_m = 0.0;                  ///< largest stored fit error S
    double error_mean_m = 0.0, error_max_m = 0.0;  ///< curve vs truth over the fitted range
    int bridged_sections = 0;  ///< stretches >= 5 m of the fitted range without wire points
    double bridged_length_m = 0.0;
    double bridged_error_mean_m = 0.0, bridged_error_max_m = 0.0;
};

WireTruthReport CompareWithWorld(const localizer::MapBuildResult& map,
                                 const std::vector<Eigen::Vector3f>& points,
                                 const worlds::World& world);

}  // namespace spanbench::cli
