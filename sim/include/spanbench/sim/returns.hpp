// Beam footprint (sub-ray pattern) and return formation for one firing.
#pragma once

#include <vector>

#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

/// One sub-ray: angular offsets from the beam axis [rad] and its share of the pulse energy.
struct SubRay {
    double h_rad = 0.0;  ///< along the azimuth direction
    double v_rad = 0.0;  ///< along the elevation direction
    double weight = 1.0;
    double inv_norm = 1.0;  ///< 1/√(1 + h² + v²): normalises axis + h·e_az + v·e_el
};

/// Sunflower pattern over the 1/e² ellipse of the divergence, Gaussian weights exp(−2ρ²)
/// normalised to sum 1. Single-ray mode (or subrays == 1) gives the axis with weight 1.
std::vector<SubRay> BeamFootprint(const LidarConfig& config);

/// A sub-ray that hit something.
struct SubHit {
    double range_m = 0.0;
    double weight = 0.0;  ///< sub-ray energy share
    double albedo = 0.0;
    double cos_incidence = 1.0;
    worlds::Label label = worlds::Label::kNone;
};

/// A detected return before noise: energy-weighted range of the merged hits.
struct Return {
    double range_m = 0.0;
    double energy = 0.0;        ///< Σ w·ρ·cosθ·(reference/r)²
    double reflectivity = 0.0;  ///< Σ w·ρ·cosθ: calibrated reflectivity in [0, 1]
    worlds::Label label = worlds::Label::kNone;
};

/// Sorts `hits` by range, merges hits closer than return_separation_m into one return (mixed
/// pixels), keeps those with energy ≥ min_return_energy and selects by the return mode:
/// strongest, last, or dual (strongest and last; the second strongest when they coincide).
/// Writes up to 2 returns, strongest first for dual; returns the count.
int FormReturns(std::vector<SubHit>& hits, const LidarConfig& config, Return out[2]);

}  // namespace spanbench::sim
