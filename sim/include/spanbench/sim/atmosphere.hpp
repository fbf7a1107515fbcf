// Rain and fog (the conditions file's `mapping:` / `inspection:` weather): two-way Beer–Lambert
// extinction of the echo energy and false returns from droplets at short range. Clear air by
// default (the recordings are then byte-identical to before).
#pragma once

#include <yaml-cpp/yaml.h>

#include "spanbench/worlds/random.hpp"

namespace spanbench::config {
class Reader;
}

namespace spanbench::sim {

struct AtmosphereConfig {
    double visibility_m = 0.0;    ///< meteorological visibility in fog; 0: no fog
    double rain_rate_mmph = 0.0;  ///< 0: no rain
    /// Per firing: probability of one false echo from droplets, its range distributed as the
    /// single-scattering backscatter ∝ exp(−2σr)/r² over [min range, false_return_max_range_m].
    double false_return_probability = 0.0;
    double false_return_max_range_m = 10.0;
    /// σ [1/m] of the air: fog (Koschmieder) plus rain (ITU-R P.1814-0); extinctions add.
    double extinction_per_m() const;
    bool Clear() const {
        return visibility_m == 0.0 && rain_rate_mmph == 0.0 && false_return_probability == 0.0;
    }
};

/// Koschmieder: σ = 3.912 / V (the 2 % contrast threshold of the visibility); 0 for V = 0.
double FogExtinction(double visibility_m);
/// ITU-R P.1814-0 (2007, free-space optical links; Carbonneau's fit): γ = 1.076·R^0.67 dB/km,
/// R in mm/h, i.e. σ = γ·ln 10 / 10⁴ per metre (drops ≫ λ: the same at 905 nm). P.1814-1
/// (2025) makes k, α depend on the drop-size shape (docs/sim-model.md, "Sensor-side faults").
double RainExtinction(double rain_rate_mmph);
/// A false echo's range: density ∝ exp(−2σr)/r² on [r0, r1] (1/r² by inversion, then the
/// attenuation by rejection).
double DrawFalseReturnRange(random::Stream& rng, double sigma, double r0, double r1);

/// Reads the atmosphere keys of one flight's weather section (the caller finishes it).
void ReadAtmosphere(config::Reader& weather, AtmosphereConfig* air);
YAML::Node AtmosphereToYaml(const AtmosphereConfig& air);

}  // namespace spanbench::sim
