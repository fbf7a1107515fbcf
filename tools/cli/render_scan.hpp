// A scan's points as renderer batches, coloured by label, intensity, ring or error.
#pragma once

#include <string>
#include <vector>

#include "render_flight.hpp"
#include "spanbench/common/tum.hpp"
#include "spanbench/render/scene.hpp"

namespace spanbench::cli {

enum class ColorMode { kLabel, kIntensity, kRing, kError };
/// "label", "intensity", "ring" or "error"; throws UsageError otherwise.
ColorMode ParseColor(const std::string& s);

struct Estimate {
    std::string name;  ///< from estimate_<name>.tum
    std::vector<io::StampedPose> poses;
};

/// Robust range of a scalar for the colour bar: 1st to 99th percentile (from 0 when
/// `from_zero`), never narrower than 1e-3 of its magnitude.
std::pair<double, double> Range(std::vector<double> v, bool from_zero);

/// The scan's points with a legend or colour bar. kError draws them where the first estimate
/// puts them (its pose at the scan start), coloured by the distance to their true place;
/// throws UsageError without an estimate.
void AddScan(const WorldScan& scan, ColorMode mode, const std::vector<Estimate>& estimates,
             float size_px, render::Scene& scene);

}  // namespace spanbench::cli
