// The localizer's YAML loaders, all defined in src/config_yaml.cpp. Each reads its mapping over
// the given defaults and validates it: an unknown key, a wrong type or a value out of range is
// a config::ConfigError naming file, line and key.
#pragma once

#include <string>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config.hpp"

namespace spanbench::localizer {

struct WireFitConfig;
struct MapBuildConfig;

/// map_error: {horizontal_sigma_m, vertical_sigma_m} (secant_plus, lio).
MapErrorConfig LoadMapErrorConfig(config::Reader& reader, const MapErrorConfig& defaults);

/// `name`'s defaults overridden by `reader` (configs/localizer/<name>.yaml).
MethodConfig LoadMethodConfig(const std::string& name, config::Reader& reader);

/// csm and imu_csm: csm:, motion:, scan:, reference_scans, degraded_score. scan.voxel_m not
/// given: csm.resolution_m as read.
CsmLocalizerConfig LoadCsmLocalizerConfig(config::Reader& reader,
                                          const CsmLocalizerConfig& defaults = {});
ImuCsmLocalizerConfig LoadImuCsmLocalizerConfig(config::Reader& reader,
                                                const ImuCsmLocalizerConfig& defaults = {});
/// imu_csm's keys plus keyframe_distance_m, secant: and secant_scan:.
SecantLocalizerConfig LoadSecantLocalizerConfig(config::Reader& reader,
                                                const SecantLocalizerConfig& defaults = {});
/// secant_plus: imu:, measurement:, scan:, max_iterations, convergence_m, convergence_deg,
/// degenerate_eigenvalue, lost_after_s, map_error (config_yaml_eskf.cpp).
SecantPlusLocalizerConfig LoadSecantPlusLocalizerConfig(
    config::Reader& reader, const SecantPlusLocalizerConfig& defaults = {});
/// lio: imu:, measurement:, hold:, scan:, max_iterations, convergence_m, convergence_deg,
/// degenerate_eigenvalue, lost_after_s, map_error (config_yaml_eskf.cpp).
LioLocalizerConfig LoadLioLocalizerConfig(config::Reader& reader,
                                          const LioLocalizerConfig& defaults = {});
/// ndt: / gicp:, motion:, scan:, map_voxel_m, wire_spacing_m, inlier_distance_m,
/// degraded_inlier_ratio.
NdtLocalizerConfig LoadNdtLocalizerConfig(config::Reader& reader,
                                          const NdtLocalizerConfig& defaults = {});
GicpLocalizerConfig LoadGicpLocalizerConfig(config::Reader& reader,
                                            const GicpLocalizerConfig& defaults = {});

// The components.
CsmConfig LoadCsmConfig(config::Reader& reader, const CsmConfig& defaults = {});
MotionConfig LoadMotionConfig(config::Reader& reader, const MotionConfig& defaults = {});
ImuBiasConfig LoadImuBiasConfig(config::Reader& reader, const ImuBiasConfig& defaults = {});
ScanConfig LoadScanConfig(config::Reader& reader, const ScanConfig& defaults = {});
IntegrityConfig LoadIntegrityConfig(config::Reader& reader, const IntegrityConfig& defaults = {});
SecantConfig LoadSecantConfig(config::Reader& reader, const SecantConfig& defaults = {});
NdtParams LoadNdtParams(config::Reader& reader, const NdtParams& defaults = {});
GicpParams LoadGicpParams(config::Reader& reader, const GicpParams& defaults = {});
EskfNoiseConfig LoadEskfNoiseConfig(config::Reader& reader, const EskfNoiseConfig& defaults = {});
LioMatchConfig LoadLioMatchConfig(config::Reader& reader, const LioMatchConfig& defaults = {});
LioHoldConfig LoadLioHoldConfig(config::Reader& reader, const LioHoldConfig& defaults = {});
WireAidConfig LoadWireAidConfig(config::Reader& reader, const WireAidConfig& defaults = {});

// Prior-map building (configs/localizer/map.yaml); the structs are in map_builder.hpp and
// wire_fit.hpp.
WireFitConfig LoadWireFitConfig(config::Reader& reader);
MapBuildConfig LoadMapBuildConfig(config::Reader& reader);

}  // namespace spanbench::localizer
