// Typed method configs: DefaultConfig(name) is what the YAML loader gives for an empty mapping
// and for the shipped configs/localizer/<name>.yaml, field by field; a method builds from it.
#include <gtest/gtest.h>

#include <tuple>

#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {
namespace {

// Every field, so that two configs compare with ==.
auto Fields(const CsmConfig& c) {
    return std::tie(c.resolution_m, c.blur_sigma_m, c.window_xy_m, c.window_z_m, c.window_yaw_deg,
                    c.yaw_step_deg, c.branch_depth, c.search_voxel_m, c.branch_and_bound, c.refine,
                    c.refine_yaw, c.refine_structure_radius_m, c.prior_weight_per_m2,
                    c.prior_weight_per_deg2);
}
auto Fields(const ImuBiasConfig& c) {
    return std::tie(c.static_init, c.min_still_s, c.still_spread_ratio, c.online,
                    c.gyro_noise_density, c.gyro_random_walk, c.accel_noise_density,
                    c.turn_on_sigma_dps, c.rotation_noise_deg, c.gate_sigma);
}
auto Fields(const MotionConfig& c) {
    return std::tuple_cat(std::tie(c.use_imu, c.deskew, c.velocity_smoothing, c.tilt_gain,
                                   c.tilt_accel_tolerance_mps2, c.tilt_compensates_acceleration,
                                   c.gravity_mps2, c.accel_velocity, c.accel_velocity_gain),
                          Fields(c.bias));
}
auto Fields(const ScanConfig& c) {
    return std::tie(c.min_range_m, c.max_range_m, c.voxel_m, c.max_points, c.min_points);
}
auto Fields(const SecantConfig& c) {
    return std::tie(c.gate_m, c.end_margin_m, c.propagation_distance_m, c.endpoint_radius_m,
                    c.min_points, c.min_length_m, c.error_threshold_rad, c.max_iterations,
                    c.min_yaw_extent_m, c.max_along_m, c.max_lateral_m, c.max_vertical_m,
                    c.max_yaw_deg, c.conductor_link_m);
}
auto Fields(const NdtParams& c) {
    return std::tie(c.resolution_m, c.step_size_m, c.epsilon, c.max_iterations);
}
auto Fields(const GicpParams& c) {
    return std::tie(c.max_correspondence_m, c.k_correspondences, c.epsilon, c.max_iterations);
}
auto Fields(const EskfNoiseConfig& c) {
    return std::tie(c.gyroscope_noise_density, c.gyroscope_random_walk,
                    c.accelerometer_noise_density, c.accelerometer_random_walk, c.gravity_mps2,
                    c.accel_bias_sigma_mps2, c.gyro_bias_sigma_radps, c.position_sigma_m,
                    c.velocity_sigma_mps, c.attitude_sigma_deg);
}
auto Fields(const WireAidConfig& c) {
    return std::tie(c.range_noise_sigma_m, c.beam_divergence_mrad, c.wire_end_margin_m,
                    c.wire_gate_chi2, c.plane_gate_chi2, c.plane_radius_m, c.plane_min_neighbours,
                    c.plane_max_eigen_ratio, c.max_wire_points, c.max_tower_points, c.huber_k,
                    c.map_sigma_m, c.cloud_sigma_m, c.map_error_persists, c.map_error_length_m,
                    c.sag_temperature_sigma_k, c.expansion_per_k, c.swing_sigma_deg,
                    c.shape_walk_m_per_sqrt_s, c.shape_correlation, c.consider_shapes);
}
auto Fields(const LioMatchConfig& c) {
    return std::tie(c.map_voxel_m, c.wire_spacing_m, c.plane_neighbours, c.max_neighbour_distance_m,
                    c.plane_tolerance_m, c.range_noise_sigma_m, c.beam_divergence_mrad,
                    c.map_sigma_m, c.gate_chi2, c.huber_k);
}
auto Fields(const LioHoldConfig& c) {
    return std::tie(c.detect, c.min_still_s, c.still_spread_ratio, c.zupt_sigma_mps);
}

template <class C>
bool Same(const C& a, const C& b) {
    return Fields(a) == Fields(b);
}

template <class C>
bool SameCsmFamily(const C& a, const C& b) {
    return Same(a.csm, b.csm) && Same(a.motion, b.motion) && Same(a.scan, b.scan) &&
           a.reference_scans == b.reference_scans && a.degraded_score == b.degraded_score;
}

template <class C>
bool SameScanToMap(const C& a, const C& b) {
    return Same(a.motion, b.motion) && Same(a.scan, b.scan) && a.map_voxel_m == b.map_voxel_m &&
           a.wire_spacing_m == b.wire_spacing_m && a.inlier_distance_m == b.inlier_distance_m &&
           a.degraded_inlier_ratio == b.degraded_inlier_ratio;
}

bool SameConfig(const CsmLocalizerConfig& a, const CsmLocalizerConfig& b) {
    return SameCsmFamily(a, b);
}
bool SameConfig(const ImuCsmLocalizerConfig& a, const ImuCsmLocalizerConfig& b) {
    return SameCsmFamily(a, b);
}
bool SameConfig(const SecantLocalizerConfig& a, const SecantLocalizerConfig& b) {
    return SameCsmFamily(a, b) && a.keyframe_distance_m == b.keyframe_distance_m &&
           a.tower_clearance_m == b.tower_clearance_m &&
           a.tower_steel_radius_m == b.tower_steel_radius_m &&
           a.tower_steel_depth_m == b.tower_steel_depth_m &&
           a.tower_steel_min_points == b.tower_steel_min_points && Same(a.secant, b.secant) &&
           Same(a.secant_scan, b.secant_scan);
}
bool SameConfig(const NdtLocalizerConfig& a, const NdtLocalizerConfig& b) {
    return SameScanToMap(a, b) && Same(a.ndt, b.ndt);
}
bool SameConfig(const GicpLocalizerConfig& a, const GicpLocalizerConfig& b) {
    return SameScanToMap(a, b) && Same(a.gicp, b.gicp);
}
bool SameConfig(const SecantPlusLocalizerConfig& a, const SecantPlusLocalizerConfig& b) {
    return Same(a.imu, b.imu) && Same(a.measurement, b.measurement) && Same(a.scan, b.scan) &&
           a.max_iterations == b.max_iterations && a.convergence_m == b.convergence_m &&
           a.convergence_deg == b.convergence_deg &&
           a.degenerate_eigenvalue == b.degenerate_eigenvalue && a.lost_after_s == b.lost_after_s;
}
bool SameConfig(const LioLocalizerConfig& a, const LioLocalizerConfig& b) {
    return Same(a.imu, b.imu) && Same(a.measurement, b.measurement) && Same(a.hold, b.hold) &&
           Same(a.scan, b.scan) && a.max_iterations == b.max_iterations &&
           a.convergence_m == b.convergence_m && a.convergence_deg == b.convergence_deg &&
           a.degenerate_eigenvalue == b.degenerate_eigenvalue && a.lost_after_s == b.lost_after_s;
}

bool SameConfig(const MethodConfig& a, const MethodConfig& b) {
    if (a.index() != b.index()) return false;
    return std::visit(
        [&b](const auto& x) { return SameConfig(x, std::get<std::decay_t<decltype(x)>>(b)); }, a);
}

class ConfigOf : public testing::TestWithParam<std::string> {};

TEST_P(ConfigOf, DefaultsEqualTheLoaderOnAnEmptyMapping) {
    config::Reader empty(YAML::Node(), "<empty>");
    const MethodConfig defaults = DefaultConfig(GetParam());
    EXPECT_EQ(MethodName(defaults), GetParam());
    EXPECT_TRUE(SameConfig(defaults, LoadMethodConfig(GetParam(), empty)));
}

TEST_P(ConfigOf, DefaultsEqualTheShippedYaml) {
    config::Reader r = config::Reader::FromFile(std::string(SPANBENCH_SOURCE_DIR) +
                                                "/configs/localizer/" + GetParam() + ".yaml");
    EXPECT_TRUE(SameConfig(DefaultConfig(GetParam()), LoadMethodConfig(GetParam(), r)));
}

TEST_P(ConfigOf, MethodBuildsFromDefaults) {
    const auto loc = MakeLocalizer(DefaultConfig(GetParam()), PriorMap{}, {});
    ASSERT_NE(loc, nullptr);
    EXPECT_EQ(loc->name(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(All, ConfigOf, testing::ValuesIn(LocalizerNames()),
                         [](const auto& p) { return p.param; });

TEST(Config, ImuCsmDiffersFromCsmWhereDocumented) {
    const auto csm = std::get<CsmLocalizerConfig>(DefaultConfig("csm"));
    const auto imu = std::get<ImuCsmLocalizerConfig>(DefaultConfig("imu_csm"));
    EXPECT_FALSE(csm.motion.use_imu);
    EXPECT_TRUE(imu.motion.use_imu && imu.motion.accel_velocity);
    EXPECT_EQ(imu.motion.tilt_gain, 2e-5);
    EXPECT_EQ(imu.csm.window_yaw_deg, 1.0);
    EXPECT_FALSE(imu.csm.refine || imu.csm.refine_yaw);
    EXPECT_EQ(imu.csm.refine_structure_radius_m, 6.0);
    EXPECT_EQ(imu.scan.voxel_m, imu.csm.resolution_m);
    const auto secant = std::get<SecantLocalizerConfig>(DefaultConfig("secant"));
    // Inherited, not copied; only the tilt filter's acceleration compensation and the noise
    // of the rotations the gyro bias is estimated from (key frames, not CSM frames) differ.
    EXPECT_TRUE(secant.motion.tilt_compensates_acceleration);
    EXPECT_FALSE(imu.motion.tilt_compensates_acceleration);
    EXPECT_EQ(imu.motion.bias.rotation_noise_deg, 0.11);
    EXPECT_EQ(secant.motion.bias.rotation_noise_deg, 0.1);
    ImuCsmLocalizerConfig secant_as_imu = secant;
    secant_as_imu.motion.tilt_compensates_acceleration = false;
    secant_as_imu.motion.bias.rotation_noise_deg = imu.motion.bias.rotation_noise_deg;
    EXPECT_TRUE(SameCsmFamily<ImuCsmLocalizerConfig>(secant_as_imu, imu));
    EXPECT_EQ(secant.secant_scan.max_range_m, 100.0);
    EXPECT_EQ(secant.secant_scan.voxel_m, 0.0);
}

TEST(Config, ScanVoxelFollowsTheCsmResolutionWhenNotGiven) {
    for (const std::string name : {"csm", "imu_csm", "secant"}) {
        config::Reader r = config::Reader::FromString("csm:\n  resolution_m: 0.3\n");
        const MethodConfig c = LoadMethodConfig(name, r);
        std::visit(
            [](const auto& m) {
                if constexpr (!std::is_base_of_v<ScanToMapLocalizerConfig,
                                                 std::decay_t<decltype(m)>>) {
                    EXPECT_EQ(m.scan.voxel_m, 0.3);
                }
            },
            c);
        config::Reader given =
            config::Reader::FromString("csm:\n  resolution_m: 0.3\nscan:\n  voxel_m: 0.7\n");
        std::visit(
            [](const auto& m) {
                if constexpr (!std::is_base_of_v<ScanToMapLocalizerConfig,
                                                 std::decay_t<decltype(m)>>) {
                    EXPECT_EQ(m.scan.voxel_m, 0.7);
                }
            },
            LoadMethodConfig(name, given));
    }
}

TEST(Config, ComparisonSeesEveryChangedField) {
    auto changed = std::get<SecantLocalizerConfig>(DefaultConfig("secant"));
    changed.secant_scan.min_points = 2;
    EXPECT_FALSE(SameConfig(DefaultConfig("secant"), MethodConfig(changed)));
    auto ndt = std::get<NdtLocalizerConfig>(DefaultConfig("ndt"));
    ndt.motion.accel_velocity_gain = 0.5;
    EXPECT_FALSE(SameConfig(DefaultConfig("ndt"), MethodConfig(ndt)));
    EXPECT_FALSE(SameConfig(DefaultConfig("csm"), DefaultConfig("imu_csm")));
}

TEST(Config, UnknownNameIsAConfigError) {
    EXPECT_THROW(DefaultConfig("slam9000"), config::ConfigError);
    config::Reader empty(YAML::Node(), "x.yaml");
    EXPECT_THROW(LoadMethodConfig("slam9000", empty), config::ConfigError);
}

TEST(Config, SecantYamlOverridesInheritedKeys) {
    config::Reader r =
        config::Reader::FromString("keyframe_distance_m: 20\ncsm:\n  window_xy_m: 2\n");
    const auto c = std::get<SecantLocalizerConfig>(LoadMethodConfig("secant", r));
    EXPECT_EQ(c.keyframe_distance_m, 20.0);
    EXPECT_EQ(c.csm.window_xy_m, 2.0);
    EXPECT_EQ(c.csm.window_yaw_deg, 1.0);  // still imu_csm's default
}

}  // namespace
}  // namespace spanbench::localizer
