// The prior map on disk: map.yaml (wires, Sec. III-B storage) + towers.pcd (the cloud), and the
// PCD helpers it uses (defined in map_io.cpp and pcd_io.cpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

/// Writes `dir/map.yaml` and `dir/towers.pcd` atomically; creates `dir`.
void SaveMap(const PriorMap& map, const std::string& dir);
/// Reads what SaveMap wrote, bit-exact. Throws config::ConfigError (file:line: key) on bad input.
PriorMap LoadMap(const std::string& dir);

/// Binary PCD with float fields x y z (the subset towers.pcd uses).
void WritePcdXyz(const std::string& path, const std::vector<Eigen::Vector3f>& points);
std::vector<Eigen::Vector3f> ReadPcdXyz(const std::string& path);

}  // namespace spanbench::localizer
