// Typed method configs: one struct per method with its defaults as member initialisers
// (configs/localizer/<method>.yaml only overrides them), and DefaultConfig(name). Build a method
// from one with MakeLocalizer(const MethodConfig&, ...) in localizer.hpp; no YAML needed.
#pragma once

#include <string>
#include <variant>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/csm.hpp"
#include "spanbench/localizer/motion.hpp"
#include "spanbench/localizer/secant.hpp"

namespace spanbench::localizer {

/// Scan preparation every method does: deskew, crop to the range band, voxel-downsample, thin.
struct ScanConfig {
    double min_range_m = 1.0;
    double max_range_m = 60.0;
    double voxel_m = 0.4;    ///< downsampling voxel; 0 keeps every point
    int max_points = 20000;  ///< evenly thinned beyond this (biases sub-cell refinement)
    int min_points = 20;     ///< fewer usable points: the frame is lost
};

/// The defaults in which the methods differ from the component structs' own.
namespace defaults {

/// csm: constant-velocity prediction and deskewing, no IMU.
inline MotionConfig CsmMotion() {
    MotionConfig m;
    m.use_imu = false;
    return m;
}

/// imu_csm trusts the gyro's yaw: a narrow yaw window, no yaw in the refinement (scan-to-scan
/// refinement on VLP-16 rings is biased towards zero motion). The IMU prediction is a motion
/// prior on the lattice search, and sparse wire samples are drawn out along their lines; the
/// sub-cell refinement, which pulls the sparse samples back onto the previous scan's, is off.
inline CsmConfig ImuCsmMatcher() {
    CsmConfig c;
    c.window_yaw_deg = 1.0;
    c.refine = false;
    c.refine_yaw = false;
    c.refine_structure_radius_m = 6.0;
    c.prior_weight_per_m2 = 1.0;
    c.prior_weight_per_deg2 = 1.0;
    return c;
}

/// imu_csm: accelerometer-integrated velocity; a tilt filter of 250 s at 200 Hz, longer than
/// any acceleration phase (forward acceleration tilts the apparent vertical).
inline MotionConfig ImuCsmMotion() {
    MotionConfig m;
    m.tilt_gain = 0.00002;
    m.accel_velocity = true;
    return m;
}

/// secant's key-frame scan: full resolution and the sensor's whole range.
inline ScanConfig SecantScan() {
    ScanConfig s;
    s.max_range_m = 100.0;
    s.voxel_m = 0.0;
    s.max_points = 60000;
    s.min_points = 1;
    return s;
}

/// ndt, gicp: a 0.5 m scan voxel.
inline ScanConfig ScanToMapScan() {
    ScanConfig s;
    s.voxel_m = 0.5;
    return s;
}

}  // namespace defaults

/// csm: scan-to-scan correlative matching (Olson 2009), roll/pitch held (Sec. V baseline).
struct CsmLocalizerConfig {
    CsmConfig csm;
    MotionConfig motion = defaults::CsmMotion();
    ScanConfig scan;              ///< YAML without scan.voxel_m: csm.resolution_m
    int reference_scans = 1;      ///< previous scans in the likelihood grid
    double degraded_score = 0.2;  ///< normalized CSM score below this: kDegraded
};

/// imu_csm: CSM around the IMU prediction, roll/pitch from the IMU attitude (Sec. V baseline).
struct ImuCsmLocalizerConfig {
    CsmConfig csm = defaults::ImuCsmMatcher();
    MotionConfig motion = defaults::ImuCsmMotion();
    ScanConfig scan;              ///< YAML without scan.voxel_m: csm.resolution_m
    int reference_scans = 1;      ///< previous scans in the likelihood grid
    double degraded_score = 0.2;  ///< normalized CSM score below this: kDegraded
};

/// secant, the paper's combined method (Sec. V): imu_csm every frame; key frames every
/// keyframe_distance_m travelled (since the last attempt) get the secant-slope correction
/// against the map's wires, except within tower_clearance_m (horizontal) of a tower.
/// Its tilt filter compensates the linear acceleration (imu_csm's, the baseline, does not).
struct SecantLocalizerConfig : ImuCsmLocalizerConfig {
    SecantLocalizerConfig() { motion.tilt_compensates_acceleration = true; }
    double keyframe_distance_m = 10.0;
    /// Near a tower the wires end in insulators and jumpers and CSM has the tower's steel: the
    /// paper's key frames serve the span (areas B and D of Sec. V).
    double tower_clearance_m = 40.0;
    /// A wire end is on a tower when at least tower_steel_min_points map points lie within
    /// tower_steel_radius_m of it horizontally, tower_steel_depth_m to twice that below it:
    /// the tower's body (a fragment's end mid-span has air below, down to the ground clearance).
    double tower_steel_radius_m = 8.0;
    double tower_steel_depth_m = 8.0;
    int tower_steel_min_points = 20;
    SecantConfig secant;
    ScanConfig secant_scan = defaults::SecantScan();
};

struct NdtParams {
    double resolution_m = 2.0;  ///< NDT cell size
    double step_size_m = 0.1;   ///< More-Thuente maximum step
    double epsilon = 1e-4;      ///< transformation epsilon (0.01 stops PCL 1.13 after one step)
    int max_iterations = 30;
};

struct GicpParams {
    double max_correspondence_m = 2.0;
    int k_correspondences = 20;  ///< neighbours for each point's covariance
    double epsilon = 1e-4;
    int max_iterations = 30;
};

/// What ndt and gicp share: scan-to-map against the prior map cloud with IMU or
/// constant-velocity prediction, as hdl_localization does.
struct ScanToMapLocalizerConfig {
    MotionConfig motion;
    ScanConfig scan = defaults::ScanToMapScan();
    double map_voxel_m = 0.5;            ///< target cloud downsampling
    double wire_spacing_m = 0.5;         ///< wire curves sampled into the target cloud
    double inlier_distance_m = 1.0;      ///< for the score: fraction of scan points this close
    double degraded_inlier_ratio = 0.3;  ///< below: kDegraded
};

/// ndt: PCL NormalDistributionsTransform scan-to-map.
struct NdtLocalizerConfig : ScanToMapLocalizerConfig {
    NdtParams ndt;
};

/// gicp: PCL GeneralizedIterativeClosestPoint scan-to-map.
struct GicpLocalizerConfig : ScanToMapLocalizerConfig {
    GicpParams gicp;
};

/// Any method's config; the alternative picks the method.
using MethodConfig = std::variant<CsmLocalizerConfig, ImuCsmLocalizerConfig, NdtLocalizerConfig,
                                  GicpLocalizerConfig, SecantLocalizerConfig>;

/// Method `name`'s defaults ("csm", "imu_csm", "ndt", "gicp", "secant"); throws
/// config::ConfigError on an unknown name.
MethodConfig DefaultConfig(const std::string& name);

/// The method name of a config ("csm" for a CsmLocalizerConfig, ...).
std::string MethodName(const MethodConfig& config);

}  // namespace spanbench::localizer
