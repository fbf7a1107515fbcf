// secant_plus's typed config: defaults are the ADIS16448's densities, the YAML loader is strict.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "spanbench/localizer/config_yaml.hpp"

namespace spanbench::localizer {
namespace {

TEST(SecantPlusConfig, ImuDefaultsAreTheAdis16448s) {
    const YAML::Node imu =
        YAML::LoadFile(std::string(SPANBENCH_SOURCE_DIR) + "/configs/imus/adis16448.yaml");
    const auto c = std::get<SecantPlusLocalizerConfig>(DefaultConfig("secant_plus"));
    EXPECT_EQ(c.imu.gyroscope_noise_density, imu["gyroscope_noise_density"].as<double>());
    EXPECT_EQ(c.imu.gyroscope_random_walk, imu["gyroscope_random_walk"].as<double>());
    EXPECT_EQ(c.imu.accelerometer_noise_density, imu["accelerometer_noise_density"].as<double>());
    EXPECT_EQ(c.imu.accelerometer_random_walk, imu["accelerometer_random_walk"].as<double>());
    EXPECT_EQ(c.imu.gravity_mps2, imu["gravity_mps2"].as<double>());
}

TEST(SecantPlusConfig, LoaderOverridesAndRejectsBadKeysWithTheirLine) {
    config::Reader ok(YAML::Load("measurement:\n  max_wire_points: 500\nlost_after_s: 1.5\n"),
                      "sp.yaml");
    const auto c = std::get<SecantPlusLocalizerConfig>(LoadMethodConfig("secant_plus", ok));
    EXPECT_EQ(c.measurement.max_wire_points, 500);
    EXPECT_EQ(c.lost_after_s, 1.5);
    EXPECT_EQ(c.measurement.max_tower_points, WireAidConfig{}.max_tower_points);
    const auto error_of = [](const std::string& text) -> std::string {
        config::Reader r(YAML::Load(text), "sp.yaml");
        try {
            LoadMethodConfig("secant_plus", r);
        } catch (const config::ConfigError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error_of("imu:\n  gyro_noise: 1\n").find("sp.yaml:2"), std::string::npos);
    EXPECT_NE(error_of("measurement:\n  huber_k: -1\n").find("huber_k"), std::string::npos);
    EXPECT_NE(error_of("max_iterations: 0\n").find("max_iterations"), std::string::npos);
    EXPECT_NE(error_of("scan:\n  voxel_m: x\n").find("voxel_m"), std::string::npos);
}

}  // namespace
}  // namespace spanbench::localizer
