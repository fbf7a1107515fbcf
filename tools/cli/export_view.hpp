// What `spanbench export --format mcap` shows beside the flight, read and checked before anything
// is written: the prior map (--map) as the plain geometry the sim room draws (so sim needs no
// localizer) and estimates (--estimate) as trajectories in the flight's time.
#pragma once

#include <string>
#include <vector>

#include "spanbench/sim/mcap.hpp"

namespace spanbench::cli {

/// Along a wire's curve, a point at most this far from the next [m].
inline constexpr double kWireSampleM = 2.0;

/// The map folder's wires sampled along their fitted curves (ends included, at most
/// kWireSampleM apart) and its tower boxes. Throws io::DataError or config::ConfigError (exit 2)
/// naming the folder or the file.
sim::McapMapView LoadMapView(const std::string& dir);

/// The topic name an estimate file gets: its file name without the extension and an
/// `estimate_` prefix (estimate_secant_plus.tum -> secant_plus), any character a ROS name may not
/// hold as '_'. Throws io::DataError when nothing is left.
std::string EstimateName(const std::string& path);

/// Each TUM file as a trajectory named by EstimateName. Throws io::DataError (exit 2) naming the
/// file and line of a malformed line, of a time outside the flight's (`groundtruth`: from 1 s
/// before its first scan to 1 s after its last), and two files of the same name.
std::vector<sim::McapTrajectory> ReadEstimates(const std::vector<std::string>& files,
                                               const std::vector<io::StampedPose>& groundtruth);

}  // namespace spanbench::cli
