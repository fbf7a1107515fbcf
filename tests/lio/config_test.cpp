// lio's typed config: the IMU defaults are the ADIS16448's, as secant_plus's; the YAML loader
// is strict (unknown keys and bad values refused with file:line: key).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "spanbench/localizer/config_yaml.hpp"

namespace spanbench::localizer {
namespace {

TEST(LioConfig, ImuPriorsAreSecantPlusTurnOnBiases) {
    const auto lio = std::get<LioLocalizerConfig>(DefaultConfig("lio"));
    const auto plus = std::get<SecantPlusLocalizerConfig>(DefaultConfig("secant_plus"));
    EXPECT_EQ(lio.imu.accel_bias_sigma_mps2, plus.imu.accel_bias_sigma_mps2);
    EXPECT_EQ(lio.imu.gyro_bias_sigma_radps, plus.imu.gyro_bias_sigma_radps);
    EXPECT_EQ(lio.imu.gyroscope_noise_density, plus.imu.gyroscope_noise_density);
    EXPECT_EQ(lio.imu.accelerometer_noise_density, plus.imu.accelerometer_noise_density);
    EXPECT_EQ(lio.measurement.plane_neighbours, 5);
    EXPECT_EQ(lio.measurement.plane_tolerance_m, 0.1);
}

TEST(LioConfig, LoaderOverridesAndRejectsBadKeysWithTheirLine) {
    config::Reader ok(YAML::Load("measurement:\n  plane_neighbours: 8\nhold:\n  detect: false\n"),
                      "lio.yaml");
    const auto c = std::get<LioLocalizerConfig>(LoadMethodConfig("lio", ok));
    EXPECT_EQ(c.measurement.plane_neighbours, 8);
    EXPECT_FALSE(c.hold.detect);
    EXPECT_EQ(c.measurement.map_voxel_m, LioMatchConfig{}.map_voxel_m);
    const auto error_of = [](const std::string& text) -> std::string {
        config::Reader r(YAML::Load(text), "lio.yaml");
        try {
            LoadMethodConfig("lio", r);
        } catch (const config::ConfigError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error_of("max_iterations: 4\nmeasurement:\n  planes: 1\n").find("lio.yaml:3"),
              std::string::npos);
    EXPECT_NE(error_of("measurement:\n  plane_neighbours: 2\n").find("plane_neighbours"),
              std::string::npos);
    EXPECT_NE(error_of("hold:\n  zupt_sigma_mps: 0\n").find("zupt_sigma_mps"), std::string::npos);
    EXPECT_NE(error_of("wire_model: true\n").find("wire_model"), std::string::npos);
}

}  // namespace
}  // namespace spanbench::localizer
