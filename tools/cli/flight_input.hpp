// A recorded flight given on the command line: anything but a complete recording is bad input.
#pragma once

#include <memory>
#include <string>

#include "spanbench/sim/recording.hpp"

namespace spanbench::cli {

/// Throws cli::UsageError (exit 2) unless `dir` holds a complete recording.
std::unique_ptr<sim::FlightReader> OpenRecordedFlight(const std::string& dir);

}  // namespace spanbench::cli
