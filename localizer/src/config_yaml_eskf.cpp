// The YAML loaders of the two error-state filters' configs (configs/localizer/secant_plus.yaml,
// lio.yaml): strict, over the typed defaults, unknown keys refused with file:line: key.
#include "spanbench/localizer/config_yaml.hpp"

namespace spanbench::localizer {

namespace {

// The keys both filters share: imu:, scan:, the iteration and status keys, map_error:; then
// every key must have been read.
template <class Config>
void LoadFilterKeys(config::Reader& r, const Config& defaults, Config* c) {
    config::Reader imu = r.Child("imu");
    c->imu = LoadEskfNoiseConfig(imu, defaults.imu);
    config::Reader scan = r.Child("scan");
    c->scan = LoadScanConfig(scan, defaults.scan);
    r.Optional("max_iterations", &c->max_iterations);
    r.Check(c->max_iterations >= 1 && c->max_iterations <= 50, "max_iterations", "in [1, 50]");
    r.Optional("convergence_m", &c->convergence_m);
    r.Check(c->convergence_m > 0.0, "convergence_m", "> 0");
    r.Optional("convergence_deg", &c->convergence_deg);
    r.Check(c->convergence_deg > 0.0, "convergence_deg", "> 0");
    r.Optional("degenerate_eigenvalue", &c->degenerate_eigenvalue);
    r.Check(c->degenerate_eigenvalue >= 0.0, "degenerate_eigenvalue", ">= 0");
    r.Optional("lost_after_s", &c->lost_after_s);
    r.Check(c->lost_after_s >= 0.0, "lost_after_s", ">= 0");
    config::Reader map_error = r.Child("map_error");
    c->map_error = LoadMapErrorConfig(map_error, defaults.map_error);
    r.Finish();
}

}  // namespace

SecantPlusLocalizerConfig LoadSecantPlusLocalizerConfig(config::Reader& r,
                                                        const SecantPlusLocalizerConfig& defaults) {
    SecantPlusLocalizerConfig c = defaults;
    config::Reader measurement = r.Child("measurement");
    c.measurement = LoadWireAidConfig(measurement, defaults.measurement);
    LoadFilterKeys(r, defaults, &c);
    return c;
}

LioLocalizerConfig LoadLioLocalizerConfig(config::Reader& r, const LioLocalizerConfig& defaults) {
    LioLocalizerConfig c = defaults;
    config::Reader measurement = r.Child("measurement");
    c.measurement = LoadLioMatchConfig(measurement, defaults.measurement);
    config::Reader hold = r.Child("hold");
    c.hold = LoadLioHoldConfig(hold, defaults.hold);
    LoadFilterKeys(r, defaults, &c);
    return c;
}

LioMatchConfig LoadLioMatchConfig(config::Reader& r, const LioMatchConfig& defaults) {
    LioMatchConfig c = defaults;
    const auto positive = [&](const char* key, double* v) {
        r.Optional(key, v);
        r.Check(*v > 0.0, key, "> 0");
    };
    r.Optional("map_voxel_m", &c.map_voxel_m);
    r.Check(c.map_voxel_m >= 0.0 && c.map_voxel_m <= 10.0, "map_voxel_m", "in [0, 10]");
    r.Optional("wire_spacing_m", &c.wire_spacing_m);
    r.Check(c.wire_spacing_m > 0.01, "wire_spacing_m", "> 0.01");
    r.Optional("plane_neighbours", &c.plane_neighbours);
    r.Check(c.plane_neighbours >= 3 && c.plane_neighbours <= 50, "plane_neighbours", "in [3, 50]");
    r.Optional("max_neighbour_distance_m", &c.max_neighbour_distance_m);
    r.Check(c.max_neighbour_distance_m > 0.0 && c.max_neighbour_distance_m <= 20.0,
            "max_neighbour_distance_m", "in (0, 20]");
    positive("plane_tolerance_m", &c.plane_tolerance_m);
    positive("range_noise_sigma_m", &c.range_noise_sigma_m);
    r.Optional("beam_divergence_mrad", &c.beam_divergence_mrad);
    r.Check(c.beam_divergence_mrad >= 0.0, "beam_divergence_mrad", ">= 0");
    r.Optional("map_sigma_m", &c.map_sigma_m);
    r.Check(c.map_sigma_m >= 0.0, "map_sigma_m", ">= 0");
    positive("gate_chi2", &c.gate_chi2);
    positive("huber_k", &c.huber_k);
    r.Finish();
    return c;
}

LioHoldConfig LoadLioHoldConfig(config::Reader& r, const LioHoldConfig& defaults) {
    LioHoldConfig c = defaults;
    r.Optional("detect", &c.detect);
    r.Optional("min_still_s", &c.min_still_s);
    r.Check(c.min_still_s >= 0.05 && c.min_still_s <= 600.0, "min_still_s", "in [0.05, 600]");
    r.Optional("still_spread_ratio", &c.still_spread_ratio);
    r.Check(c.still_spread_ratio >= 1.0, "still_spread_ratio", ">= 1");
    r.Optional("zupt_sigma_mps", &c.zupt_sigma_mps);
    r.Check(c.zupt_sigma_mps > 0.0, "zupt_sigma_mps", "> 0");
    r.Finish();
    return c;
}

}  // namespace spanbench::localizer
