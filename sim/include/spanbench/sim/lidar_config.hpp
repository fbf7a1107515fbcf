// VLP-16 model configuration (configs/sensors/vlp16.yaml). Defaults are the datasheet / driver
// figures of docs/physical-defaults.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "spanbench/sim/self_occlusion.hpp"

namespace spanbench::config {
class Reader;
}

namespace spanbench::sim {

enum class BeamMode { kSingle, kDivergence };
enum class ReturnMode { kStrongest, kLast, kDual };

struct LidarConfig {
    std::string name = "vlp16";
    /// Per laser id, in firing order.
    std::vector<double> elevation_deg = {-15, 1, -13, 3,  -11, 5,  -9, 7,
                                         -7,  9, -5,  11, -3,  13, -1, 15};
    std::vector<double> vertical_offset_mm = {11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1,
                                              5.1,  -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2};
    double laser_period_us = 2.304;      ///< between consecutive lasers of one sequence
    double sequence_period_us = 55.296;  ///< 16 firings plus recharge
    double rotation_hz = 10.0;           ///< 5–20 Hz
    double min_range_m = 0.9;
    double max_range_m = 100.0;
    double range_noise_sigma_m = 0.03;
    double range_quantum_m = 0.002;
    BeamMode beam_mode = BeamMode::kDivergence;
    double divergence_h_mrad = 3.0;  ///< full angle (1/e² diameter), horizontal
    double divergence_v_mrad = 1.5;  ///< full angle, vertical
    int subrays = 8;                 ///< sub-rays per footprint in divergence mode (1–16)
    ReturnMode return_mode = ReturnMode::kStrongest;
    /// Returns closer than this merge into one (mixed pixel) [m].
    double return_separation_m = 1.0;
    /// A return needs Σ w·ρ·cosθ·(reference/r)² ≥ this: a ρ = 0.1 full-footprint target at
    /// the reference range is just detected.
    double min_return_energy = 0.1;
    double energy_reference_range_m = 100.0;
    Eigen::Isometry3d T_body_lidar = Eigen::Isometry3d::Identity();
    /// Scan seam: a scan starts when the firing azimuth (clockwise from +x seen from above,
    /// as the Velodyne packet azimuth) crosses this angle, as velodyne_driver's `cut_angle`
    /// does; 0 = scans start at azimuth 0 (as before).
    double cut_angle_deg = 0.0;
    /// Sectors the airframe blocks, with its near-range clutter (self_occlusion.hpp).
    std::vector<BlockedSector> self_occlusion;

    int lasers() const { return static_cast<int>(elevation_deg.size()); }
    double scan_period_s() const { return 1.0 / rotation_hz; }
    /// Scan k spans [k·T + offset, (k + 1)·T + offset): the time the head turns to the cut.
    double scan_offset_s() const { return cut_angle_deg / 360.0 * scan_period_s(); }
    double sequence_period_s() const { return sequence_period_us * 1e-6; }
    double laser_period_s() const { return laser_period_us * 1e-6; }
    /// 360°·f·sequence period.
    double azimuth_step_deg() const { return 360.0 * rotation_hz * sequence_period_s(); }
    /// Single-return firings per second of this configuration.
    double firings_per_s() const { return lasers() / sequence_period_s(); }
};

LidarConfig LoadLidarConfig(config::Reader& reader);
LidarConfig LoadLidarConfigFile(const std::string& path);
/// The config as a YAML mapping that LoadLidarConfig reads back unchanged.
YAML::Node LidarConfigToYaml(const LidarConfig& config);

/// Extrinsics in YAML: {translation_m: [x, y, z], rpy_deg: [roll, pitch, yaw]} (R = Rz·Ry·Rx).
Eigen::Isometry3d ReadPose(config::Reader reader);
YAML::Node PoseToYaml(const Eigen::Isometry3d& T);

}  // namespace spanbench::sim
