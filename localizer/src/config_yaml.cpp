// The YAML loaders of the method configs and their components (the prior-map build config is
// in config_yaml_map.cpp). Each reads over its defaults, checks ranges and rejects unknown keys.
#include "spanbench/localizer/config_yaml.hpp"

#include "methods.hpp"

namespace spanbench::localizer {
namespace {

// csm and imu_csm share every key; they differ in the defaults only.
template <class Config>
Config LoadCsmFamily(config::Reader& r, const Config& defaults) {
    Config c = defaults;
    config::Reader csm = r.Child("csm");
    c.csm = LoadCsmConfig(csm, defaults.csm);
    config::Reader motion = r.Child("motion");
    c.motion = LoadMotionConfig(motion, defaults.motion);
    ScanConfig scan_defaults = defaults.scan;
    scan_defaults.voxel_m = c.csm.resolution_m;
    config::Reader scan = r.Child("scan");
    c.scan = LoadScanConfig(scan, scan_defaults);
    r.Optional("reference_scans", &c.reference_scans);
    r.Check(c.reference_scans >= 1 && c.reference_scans <= 20, "reference_scans", "in [1, 20]");
    r.Optional("degraded_score", &c.degraded_score);
    r.Check(c.degraded_score >= 0.0 && c.degraded_score <= 1.0, "degraded_score", "in [0, 1]");
    config::Reader integrity = r.Child("integrity");
    c.integrity = LoadIntegrityConfig(integrity, defaults.integrity);
    r.Finish();
    return c;
}

// The keys ndt and gicp share, after the method's own child.
template <class Config>
void LoadScanToMap(config::Reader& r, Config& c) {
    config::Reader motion = r.Child("motion");
    c.motion = LoadMotionConfig(motion, c.motion);
    config::Reader scan = r.Child("scan");
    c.scan = LoadScanConfig(scan, c.scan);
    r.Optional("map_voxel_m", &c.map_voxel_m);
    r.Check(c.map_voxel_m >= 0.0, "map_voxel_m", ">= 0");
    r.Optional("wire_spacing_m", &c.wire_spacing_m);
    r.Check(c.wire_spacing_m > 0.01, "wire_spacing_m", "> 0.01");
    r.Optional("inlier_distance_m", &c.inlier_distance_m);
    r.Check(c.inlier_distance_m > 0.0, "inlier_distance_m", "> 0");
    r.Optional("degraded_inlier_ratio", &c.degraded_inlier_ratio);
    r.Check(c.degraded_inlier_ratio >= 0.0 && c.degraded_inlier_ratio <= 1.0,
            "degraded_inlier_ratio", "in [0, 1]");
    config::Reader integrity = r.Child("integrity");
    c.integrity = LoadIntegrityConfig(integrity, c.integrity);
    config::Reader map_error = r.Child("map_error");
    c.map_error = LoadMapErrorConfig(map_error, c.map_error);
    r.Finish();
}

}  // namespace

MethodConfig LoadMethodConfig(const std::string& name, config::Reader& r) {
    if (name == "csm") return LoadCsmLocalizerConfig(r);
    if (name == "imu_csm") return LoadImuCsmLocalizerConfig(r);
    if (name == "secant") return LoadSecantLocalizerConfig(r);
    if (name == "ndt") return LoadNdtLocalizerConfig(r);
    if (name == "gicp") return LoadGicpLocalizerConfig(r);
    if (name == "secant_plus") return LoadSecantPlusLocalizerConfig(r);
    if (name == "lio") return LoadLioLocalizerConfig(r);
    throw UnknownMethodError(name, r.file());
}

CsmLocalizerConfig LoadCsmLocalizerConfig(config::Reader& r, const CsmLocalizerConfig& defaults) {
    return LoadCsmFamily(r, defaults);
}

ImuCsmLocalizerConfig LoadImuCsmLocalizerConfig(config::Reader& r,
                                                const ImuCsmLocalizerConfig& defaults) {
    return LoadCsmFamily(r, defaults);
}

SecantLocalizerConfig LoadSecantLocalizerConfig(config::Reader& r,
                                                const SecantLocalizerConfig& defaults) {
    SecantLocalizerConfig c = defaults;
    config::Reader secant = r.Child("secant");
    c.secant = LoadSecantConfig(secant, defaults.secant);
    r.Optional("keyframe_distance_m", &c.keyframe_distance_m);
    r.Check(c.keyframe_distance_m >= 0.0, "keyframe_distance_m", ">= 0");
    r.Optional("tower_clearance_m", &c.tower_clearance_m);
    r.Check(c.tower_clearance_m >= 0.0, "tower_clearance_m", ">= 0");
    r.Optional("tower_steel_radius_m", &c.tower_steel_radius_m);
    r.Check(c.tower_steel_radius_m > 0.0, "tower_steel_radius_m", "> 0");
    r.Optional("tower_steel_depth_m", &c.tower_steel_depth_m);
    r.Check(c.tower_steel_depth_m > 0.0, "tower_steel_depth_m", "> 0");
    r.Optional("tower_steel_min_points", &c.tower_steel_min_points);
    r.Check(c.tower_steel_min_points >= 1, "tower_steel_min_points", ">= 1");
    config::Reader scan = r.Child("secant_scan");
    c.secant_scan = LoadScanConfig(scan, defaults.secant_scan);
    static_cast<ImuCsmLocalizerConfig&>(c) = LoadImuCsmLocalizerConfig(r, defaults);  // the rest
    return c;
}

NdtLocalizerConfig LoadNdtLocalizerConfig(config::Reader& r, const NdtLocalizerConfig& defaults) {
    NdtLocalizerConfig c = defaults;
    config::Reader ndt = r.Child("ndt");
    c.ndt = LoadNdtParams(ndt, defaults.ndt);
    LoadScanToMap(r, c);
    return c;
}

GicpLocalizerConfig LoadGicpLocalizerConfig(config::Reader& r,
                                            const GicpLocalizerConfig& defaults) {
    GicpLocalizerConfig c = defaults;
    config::Reader gicp = r.Child("gicp");
    c.gicp = LoadGicpParams(gicp, defaults.gicp);
    LoadScanToMap(r, c);
    return c;
}

EskfNoiseConfig LoadEskfNoiseConfig(config::Reader& r, const EskfNoiseConfig& defaults) {
    EskfNoiseConfig c = defaults;
    const auto positive = [&](const char* key, double* v) {
        r.Optional(key, v);
        r.Check(*v > 0.0, key, "> 0");
    };
    positive("gyroscope_noise_density", &c.gyroscope_noise_density);
    positive("gyroscope_random_walk", &c.gyroscope_random_walk);
    positive("accelerometer_noise_density", &c.accelerometer_noise_density);
    positive("accelerometer_random_walk", &c.accelerometer_random_walk);
    positive("gravity_mps2", &c.gravity_mps2);
    positive("accel_bias_sigma_mps2", &c.accel_bias_sigma_mps2);
    positive("gyro_bias_sigma_radps", &c.gyro_bias_sigma_radps);
    positive("position_sigma_m", &c.position_sigma_m);
    positive("velocity_sigma_mps", &c.velocity_sigma_mps);
    positive("attitude_sigma_deg", &c.attitude_sigma_deg);
    r.Finish();
    return c;
}

WireAidConfig LoadWireAidConfig(config::Reader& r, const WireAidConfig& defaults) {
    WireAidConfig c = defaults;
    const auto positive = [&](const char* key, double* v) {
        r.Optional(key, v);
        r.Check(*v > 0.0, key, "> 0");
    };
    positive("range_noise_sigma_m", &c.range_noise_sigma_m);
    r.Optional("beam_divergence_mrad", &c.beam_divergence_mrad);
    r.Check(c.beam_divergence_mrad >= 0.0 && c.beam_divergence_mrad <= 50.0, "beam_divergence_mrad",
            "in [0, 50]");
    r.Optional("wire_end_margin_m", &c.wire_end_margin_m);
    r.Check(c.wire_end_margin_m >= 0.0, "wire_end_margin_m", ">= 0");
    positive("wire_gate_chi2", &c.wire_gate_chi2);
    positive("plane_gate_chi2", &c.plane_gate_chi2);
    r.Optional("plane_radius_m", &c.plane_radius_m);
    r.Check(c.plane_radius_m > 0.05 && c.plane_radius_m <= 10.0, "plane_radius_m", "in (0.05, 10]");
    r.Optional("cloud_height_only", &c.cloud_height_only);
    r.Optional("level_plane_deg", &c.level_plane_deg);
    r.Check(c.level_plane_deg >= 0.0 && c.level_plane_deg < 90.0, "level_plane_deg", "in [0, 90)");
    r.Optional("ring_spacing_deg", &c.ring_spacing_deg);
    r.Check(c.ring_spacing_deg >= 0.0 && c.ring_spacing_deg <= 45.0, "ring_spacing_deg",
            "in [0, 45]");
    r.Optional("plane_min_neighbours", &c.plane_min_neighbours);
    r.Check(c.plane_min_neighbours >= 3, "plane_min_neighbours", ">= 3");
    r.Optional("plane_max_eigen_ratio", &c.plane_max_eigen_ratio);
    r.Check(c.plane_max_eigen_ratio > 0.0 && c.plane_max_eigen_ratio <= 1.0,
            "plane_max_eigen_ratio", "in (0, 1]");
    r.Optional("max_wire_points", &c.max_wire_points);
    r.Check(c.max_wire_points >= 0 && c.max_wire_points <= 60000, "max_wire_points",
            "in [0, 60000]");
    r.Optional("max_tower_points", &c.max_tower_points);
    r.Check(c.max_tower_points >= 0 && c.max_tower_points <= 60000, "max_tower_points",
            "in [0, 60000]");
    positive("huber_k", &c.huber_k);
    r.Optional("map_sigma_m", &c.map_sigma_m);
    r.Check(c.map_sigma_m >= 0.0 && c.map_sigma_m <= 10.0, "map_sigma_m", "in [0, 10]");
    r.Optional("cloud_sigma_m", &c.cloud_sigma_m);
    r.Check(c.cloud_sigma_m >= 0.0 && c.cloud_sigma_m <= 10.0, "cloud_sigma_m", "in [0, 10]");
    r.Optional("map_error_persists", &c.map_error_persists);
    positive("map_error_length_m", &c.map_error_length_m);
    r.Optional("sag_temperature_sigma_k", &c.sag_temperature_sigma_k);
    r.Check(c.sag_temperature_sigma_k >= 0.0 && c.sag_temperature_sigma_k <= 100.0,
            "sag_temperature_sigma_k", "in [0, 100]");
    r.Optional("expansion_per_k", &c.expansion_per_k);
    r.Check(c.expansion_per_k > 0.0 && c.expansion_per_k <= 1e-4, "expansion_per_k",
            "in (0, 1e-4]");
    r.Optional("swing_sigma_deg", &c.swing_sigma_deg);
    r.Check(c.swing_sigma_deg >= 0.0 && c.swing_sigma_deg <= 45.0, "swing_sigma_deg", "in [0, 45]");
    r.Optional("shape_walk_m_per_sqrt_s", &c.shape_walk_m_per_sqrt_s);
    r.Check(c.shape_walk_m_per_sqrt_s >= 0.0 && c.shape_walk_m_per_sqrt_s <= 1.0,
            "shape_walk_m_per_sqrt_s", "in [0, 1]");
    r.Optional("shape_correlation", &c.shape_correlation);
    r.Check(c.shape_correlation >= 0.0 && c.shape_correlation < 1.0, "shape_correlation",
            "in [0, 1)");
    r.Optional("consider_shapes", &c.consider_shapes);
    r.Finish();
    return c;
}

CsmConfig LoadCsmConfig(config::Reader& r, const CsmConfig& defaults) {
    CsmConfig c = defaults;
    r.Optional("resolution_m", &c.resolution_m);
    r.Check(c.resolution_m >= 0.02 && c.resolution_m <= 5.0, "resolution_m", "in [0.02, 5]");
    r.Optional("blur_sigma_m", &c.blur_sigma_m);
    r.Check(c.blur_sigma_m > 0.0 && c.blur_sigma_m <= 5.0, "blur_sigma_m", "in (0, 5]");
    r.Optional("window_xy_m", &c.window_xy_m);
    r.Check(c.window_xy_m >= 0.0 && c.window_xy_m <= 50.0, "window_xy_m", "in [0, 50]");
    r.Optional("window_z_m", &c.window_z_m);
    r.Check(c.window_z_m >= 0.0 && c.window_z_m <= 50.0, "window_z_m", "in [0, 50]");
    r.Optional("window_yaw_deg", &c.window_yaw_deg);
    r.Check(c.window_yaw_deg >= 0.0 && c.window_yaw_deg <= 180.0, "window_yaw_deg", "in [0, 180]");
    r.Optional("yaw_step_deg", &c.yaw_step_deg);
    // Each yaw step rasterises the scan once per frame: at most 3600 steps each way.
    r.Check(c.yaw_step_deg >= 0.0 && c.yaw_step_deg <= 10.0 &&
                (c.yaw_step_deg == 0.0 || c.window_yaw_deg / c.yaw_step_deg <= 3600.0),
            "yaw_step_deg", "0 (one cell) or in [window_yaw_deg / 3600, 10]");
    r.Optional("branch_depth", &c.branch_depth);
    r.Check(c.branch_depth >= 0 && c.branch_depth <= 6, "branch_depth", "in [0, 6]");
    r.Optional("search_voxel_m", &c.search_voxel_m);
    r.Check(c.search_voxel_m >= 0.0 && c.search_voxel_m <= 10.0, "search_voxel_m", "in [0, 10]");
    r.Optional("branch_and_bound", &c.branch_and_bound);
    r.Optional("refine", &c.refine);
    r.Optional("refine_yaw", &c.refine_yaw);
    r.Optional("refine_structure_radius_m", &c.refine_structure_radius_m);
    r.Check(c.refine_structure_radius_m >= 0.0 && c.refine_structure_radius_m <= 10.0,
            "refine_structure_radius_m", "in [0, 10]");
    r.Optional("prior_weight_per_m2", &c.prior_weight_per_m2);
    r.Check(c.prior_weight_per_m2 >= 0.0 && c.prior_weight_per_m2 <= 100.0, "prior_weight_per_m2",
            "in [0, 100]");
    r.Optional("prior_weight_per_deg2", &c.prior_weight_per_deg2);
    r.Check(c.prior_weight_per_deg2 >= 0.0 && c.prior_weight_per_deg2 <= 100.0,
            "prior_weight_per_deg2", "in [0, 100]");
    r.Finish();
    return c;
}

MotionConfig LoadMotionConfig(config::Reader& r, const MotionConfig& defaults) {
    MotionConfig c = defaults;
    r.Optional("use_imu", &c.use_imu);
    r.Optional("deskew", &c.deskew);
    r.Optional("velocity_smoothing", &c.velocity_smoothing);
    r.Check(c.velocity_smoothing > 0.0 && c.velocity_smoothing <= 1.0, "velocity_smoothing",
            "in (0, 1]");
    r.Optional("tilt_gain", &c.tilt_gain);
    r.Check(c.tilt_gain >= 0.0 && c.tilt_gain < 1.0, "tilt_gain", "in [0, 1)");
    r.Optional("tilt_accel_tolerance_mps2", &c.tilt_accel_tolerance_mps2);
    r.Check(c.tilt_accel_tolerance_mps2 >= 0.0, "tilt_accel_tolerance_mps2", ">= 0");
    r.Optional("tilt_compensates_acceleration", &c.tilt_compensates_acceleration);
    r.Optional("gravity_mps2", &c.gravity_mps2);
    r.Check(c.gravity_mps2 > 0.0, "gravity_mps2", "> 0");
    r.Optional("accel_velocity", &c.accel_velocity);
    r.Optional("accel_velocity_gain", &c.accel_velocity_gain);
    r.Check(c.accel_velocity_gain >= 0.0 && c.accel_velocity_gain <= 1.0, "accel_velocity_gain",
            "in [0, 1]");
    if (r.Has("bias")) {
        config::Reader b = r.Child("bias");
        c.bias = LoadImuBiasConfig(b, c.bias);
    }
    r.Finish();
    return c;
}

ImuBiasConfig LoadImuBiasConfig(config::Reader& r, const ImuBiasConfig& defaults) {
    ImuBiasConfig c = defaults;
    r.Optional("static_init", &c.static_init);
    r.Optional("min_still_s", &c.min_still_s);
    r.Check(c.min_still_s >= 0.05 && c.min_still_s <= 600.0, "min_still_s", "in [0.05, 600]");
    r.Optional("still_spread_ratio", &c.still_spread_ratio);
    r.Check(c.still_spread_ratio >= 1.0, "still_spread_ratio", ">= 1");
    r.Optional("online", &c.online);
    const auto positive = [&r](const char* key, double* v) {
        r.Optional(key, v);
        r.Check(*v > 0.0 && *v < 1.0e3, key, "in (0, 1000)");
    };
    positive("gyro_noise_density", &c.gyro_noise_density);
    positive("gyro_random_walk", &c.gyro_random_walk);
    positive("accel_noise_density", &c.accel_noise_density);
    positive("turn_on_sigma_dps", &c.turn_on_sigma_dps);
    positive("rotation_noise_deg", &c.rotation_noise_deg);
    positive("gate_sigma", &c.gate_sigma);
    r.Finish();
    return c;
}

IntegrityConfig LoadIntegrityConfig(config::Reader& r, const IntegrityConfig& defaults) {
    IntegrityConfig c = defaults;
    r.Optional("structure_radius_m", &c.structure_radius_m);
    r.Check(c.structure_radius_m >= 0.1 && c.structure_radius_m <= 10.0, "structure_radius_m",
            "in [0.1, 10]");
    r.Optional("min_neighbours", &c.min_neighbours);
    r.Check(c.min_neighbours >= 3 && c.min_neighbours <= 1000, "min_neighbours", "in [3, 1000]");
    r.Optional("flat_ratio", &c.flat_ratio);
    r.Check(c.flat_ratio > 0.0 && c.flat_ratio < 1.0, "flat_ratio", "in (0, 1)");
    r.Optional("noise_sigma_m", &c.noise_sigma_m);
    r.Check(c.noise_sigma_m > 0.0 && c.noise_sigma_m <= 1.0, "noise_sigma_m", "in (0, 1]");
    r.Optional("max_points", &c.max_points);
    r.Check(c.max_points >= 10 && c.max_points <= 20000, "max_points", "in [10, 20000]");
    r.Optional("degenerate_ratio", &c.degenerate_ratio);
    r.Check(c.degenerate_ratio >= 0.0 && c.degenerate_ratio < 1.0, "degenerate_ratio", "in [0, 1)");
    r.Optional("degenerate_sigma_m", &c.degenerate_sigma_m);
    r.Check(c.degenerate_sigma_m >= 0.0 && c.degenerate_sigma_m <= 100.0, "degenerate_sigma_m",
            "in [0, 100]");
    r.Optional("lost_after_s", &c.lost_after_s);
    r.Check(c.lost_after_s >= 0.0 && c.lost_after_s <= 3600.0, "lost_after_s", "in [0, 3600]");
    r.Finish();
    return c;
}

ScanConfig LoadScanConfig(config::Reader& r, const ScanConfig& defaults) {
    ScanConfig c = defaults;
    r.Optional("min_range_m", &c.min_range_m);
    r.Check(c.min_range_m >= 0.0, "min_range_m", ">= 0");
    r.Optional("max_range_m", &c.max_range_m);
    r.Check(c.max_range_m > c.min_range_m && c.max_range_m <= 500.0, "max_range_m",
            "in (min_range_m, 500]");
    r.Optional("voxel_m", &c.voxel_m);
    r.Check(c.voxel_m >= 0.0 && c.voxel_m <= 10.0, "voxel_m", "in [0, 10]");
    r.Optional("max_points", &c.max_points);
    r.Check(c.max_points >= 10 && c.max_points <= 60000, "max_points", "in [10, 60000]");
    r.Optional("min_points", &c.min_points);
    r.Check(c.min_points >= 1, "min_points", ">= 1");
    r.Finish();
    return c;
}

SecantConfig LoadSecantConfig(config::Reader& r, const SecantConfig& defaults) {
    SecantConfig c = defaults;
    r.Optional("gate_m", &c.gate_m);
    r.Check(c.gate_m > 0.0, "gate_m", "> 0");
    r.Optional("end_margin_m", &c.end_margin_m);
    r.Check(c.end_margin_m >= 0.0, "end_margin_m", ">= 0");
    r.Optional("propagation_distance_m", &c.propagation_distance_m);
    r.Check(c.propagation_distance_m > 0.0, "propagation_distance_m", "> 0");
    r.Optional("endpoint_radius_m", &c.endpoint_radius_m);
    r.Check(c.endpoint_radius_m > 0.0, "endpoint_radius_m", "> 0");
    r.Optional("min_points", &c.min_points);
    r.Check(c.min_points >= 2, "min_points", ">= 2");
    r.Optional("min_length_m", &c.min_length_m);
    r.Check(c.min_length_m > 0.0, "min_length_m", "> 0");
    r.Optional("error_threshold_rad", &c.error_threshold_rad);
    r.Check(c.error_threshold_rad > 0.0, "error_threshold_rad", "> 0");
    r.Optional("max_iterations", &c.max_iterations);
    r.Check(c.max_iterations >= 1, "max_iterations", ">= 1");
    r.Optional("min_yaw_extent_m", &c.min_yaw_extent_m);
    r.Check(c.min_yaw_extent_m > 0.0, "min_yaw_extent_m", "> 0");
    r.Optional("max_along_m", &c.max_along_m);
    r.Check(c.max_along_m > 0.0, "max_along_m", "> 0");
    r.Optional("max_lateral_m", &c.max_lateral_m);
    r.Check(c.max_lateral_m > 0.0, "max_lateral_m", "> 0");
    r.Optional("max_vertical_m", &c.max_vertical_m);
    r.Check(c.max_vertical_m > 0.0, "max_vertical_m", "> 0");
    r.Optional("conductor_link_m", &c.conductor_link_m);
    r.Check(c.conductor_link_m > 0.0, "conductor_link_m", "> 0");
    r.Optional("max_yaw_deg", &c.max_yaw_deg);
    r.Check(c.max_yaw_deg > 0.0, "max_yaw_deg", "> 0");
    r.Finish();
    return c;
}

NdtParams LoadNdtParams(config::Reader& r, const NdtParams& defaults) {
    NdtParams c = defaults;
    r.Optional("resolution_m", &c.resolution_m);
    r.Check(c.resolution_m > 0.05 && c.resolution_m <= 100.0, "resolution_m",
            "in (0.05, 100] (and coarse enough for the map's box, checked against the map)");
    r.Optional("step_size_m", &c.step_size_m);
    r.Check(c.step_size_m > 0.0, "step_size_m", "> 0");
    r.Optional("epsilon", &c.epsilon);
    r.Check(c.epsilon > 0.0, "epsilon", "> 0");
    r.Optional("max_iterations", &c.max_iterations);
    r.Check(c.max_iterations >= 1, "max_iterations", ">= 1");
    r.Finish();
    return c;
}

GicpParams LoadGicpParams(config::Reader& r, const GicpParams& defaults) {
    GicpParams c = defaults;
    r.Optional("max_correspondence_m", &c.max_correspondence_m);
    r.Check(c.max_correspondence_m > 0.0, "max_correspondence_m", "> 0");
    r.Optional("k_correspondences", &c.k_correspondences);
    // k neighbours per point's covariance: PCL crashes when a cloud has fewer.
    r.Check(c.k_correspondences >= 5 && c.k_correspondences <= 100, "k_correspondences",
            "in [5, 100] (neighbours per covariance; a scan must hold more points)");
    r.Optional("epsilon", &c.epsilon);
    r.Check(c.epsilon > 0.0, "epsilon", "> 0");
    r.Optional("max_iterations", &c.max_iterations);
    r.Check(c.max_iterations >= 1, "max_iterations", ">= 1");
    r.Finish();
    return c;
}

}  // namespace spanbench::localizer
