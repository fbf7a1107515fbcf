// A recorded flight given on the command line: anything but a complete recording is bad input.
#pragma once

#include <memory>
#include <string>

#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::cli {

/// Throws cli::UsageError (exit 2) unless `dir` holds a complete recording.
std::unique_ptr<sim::FlightReader> OpenRecordedFlight(const std::string& dir);

/// Throws cli::UsageError (exit 2) naming --world when `world` (read from `world_dir`) is not
/// the world `flight` was recorded over: its meta.yaml's world name and seed must be the
/// recipe's. Scores, bounds and pictures of a flight over another world are wrong answers.
void RequireWorldOfFlight(const worlds::World& world, const std::string& world_dir,
                          const sim::FlightReader& flight);

}  // namespace spanbench::cli
