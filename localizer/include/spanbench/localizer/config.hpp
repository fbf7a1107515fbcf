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

/// The prior map's own position error against the world: the survey trajectory's, common to
/// every return matched to the map over minutes, so no update can average it away. Added to the
/// reported position covariance (a consider covariance), never to the filter's. Defaults: the
/// post-processed GNSS/INS survey the bench maps with (docs/design.md, "Worlds nobody tuned for").
struct MapErrorConfig {
    double horizontal_sigma_m = 0.03;
    double vertical_sigma_m = 0.05;
};

/// Status of the methods without a covariance of their own (csm, imu_csm, ndt, gicp): the
/// scan's point-to-structure information against the target (degeneracy.hpp).
struct IntegrityConfig {
    double structure_radius_m = 1.0;  ///< target neighbourhood of a scan point
    int min_neighbours = 5;
    double flat_ratio = 0.05;     ///< an axis spread below this share of the largest is flat
    double noise_sigma_m = 0.03;  ///< VLP-16 range accuracy (1 sigma)
    int max_points = 400;         ///< scan points evaluated (evenly thinned)
    /// Translation information's lambda_min/lambda_max below this: kDegraded. 0.01 = the
    /// weakest direction 10x less determined (in sigma) than the best one.
    double degenerate_ratio = 0.01;
    /// ... and that direction's sigma (from the evaluated points' information) above this: a
    /// direction pinned to better than it is not degenerate, however well the others are.
    double degenerate_sigma_m = 0.1;
    double lost_after_s = 1.0;  ///< no fit for longer: kLost
};

/// The defaults in which the methods differ from the component structs' own.
namespace defaults {

/// csm's target is the previous scan: one revolution, its wires crossed by each ring at a few
/// points metres apart, so a neighbourhood must span several ring crossings (as imu_csm's
/// refine_structure_radius_m).
inline IntegrityConfig ScanToScanIntegrity() {
    IntegrityConfig c;
    c.structure_radius_m = 6.0;
    return c;
}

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
/// Its scan matches' yaw is the lattice's: a step of one 0.4 m cell at the 60 m range (0.38°),
/// σ = step/√12 ≈ 0.11°.
inline MotionConfig ImuCsmMotion() {
    MotionConfig m;
    m.tilt_gain = 0.00002;
    m.accel_velocity = true;
    m.bias.rotation_noise_deg = 0.11;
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

/// secant_plus: the sensor's whole range (wires are sparse far returns), a fine voxel.
inline ScanConfig SecantPlusScan() {
    ScanConfig s;
    s.max_range_m = 100.0;
    s.voxel_m = 0.1;
    s.max_points = 60000;
    s.min_points = 1;
    return s;
}

/// lio: the sensor's whole range, FAST-LIO2's 0.5 m scan voxel, at most 2000 points.
inline ScanConfig LioScan() {
    ScanConfig s;
    s.max_range_m = 100.0;
    s.voxel_m = 0.5;
    s.max_points = 2000;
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
    IntegrityConfig integrity = defaults::ScanToScanIntegrity();
};

/// imu_csm: CSM around the IMU prediction, roll/pitch from the IMU attitude (Sec. V baseline).
struct ImuCsmLocalizerConfig {
    CsmConfig csm = defaults::ImuCsmMatcher();
    MotionConfig motion = defaults::ImuCsmMotion();
    ScanConfig scan;              ///< YAML without scan.voxel_m: csm.resolution_m
    int reference_scans = 1;      ///< previous scans in the likelihood grid
    double degraded_score = 0.2;  ///< normalized CSM score below this: kDegraded
    IntegrityConfig integrity = defaults::ScanToScanIntegrity();
};

/// secant, the paper's combined method (Sec. V): imu_csm every frame; key frames every
/// keyframe_distance_m travelled (since the last attempt) get the secant-slope correction
/// against the map's wires, except within tower_clearance_m (horizontal) of a tower.
/// Its tilt filter compensates the linear acceleration (imu_csm's, the baseline, does not).
struct SecantLocalizerConfig : ImuCsmLocalizerConfig {
    /// The gyro bias from the key frames' yaw (the wires' median yaw, ≈ 0.1°: a 0.06 m fit
    /// error over a 30 m secant), not from every CSM frame.
    SecantLocalizerConfig() {
        motion.tilt_compensates_acceleration = true;
        motion.bias.rotation_noise_deg = 0.1;
    }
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
    /// The frame's work bound: 10 steps of <= step_size_m reach 1 m, far beyond the IMU
    /// prediction's error over 0.1 s; more only walk a bad start further off.
    int max_iterations = 10;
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
    IntegrityConfig integrity;
    MapErrorConfig map_error;
};

/// ndt: PCL NormalDistributionsTransform scan-to-map.
struct NdtLocalizerConfig : ScanToMapLocalizerConfig {
    NdtParams ndt;
};

/// gicp: PCL GeneralizedIterativeClosestPoint scan-to-map.
struct GicpLocalizerConfig : ScanToMapLocalizerConfig {
    GicpParams gicp;
};

/// IMU noise of the error-state filter, Kalibr continuous-time densities (ADIS16448 defaults,
/// configs/imus/adis16448.yaml), and the bias priors.
struct EskfNoiseConfig {
    double gyroscope_noise_density = 1.6968e-4;   ///< [rad/s/sqrt(Hz)]
    double gyroscope_random_walk = 1.9393e-5;     ///< [rad/s^2/sqrt(Hz)]
    double accelerometer_noise_density = 2.0e-3;  ///< [m/s^2/sqrt(Hz)]
    double accelerometer_random_walk = 3.0e-3;    ///< [m/s^3/sqrt(Hz)]
    double gravity_mps2 = 9.80665;                ///< along -z (ENU), as the IMU model
    /// Bias priors: the sensor's unknown turn-on biases, as its data sheet gives them
    /// (ADIS16448 Rev. H, Table 1, initial bias error 1 sigma: 16 mg, 0.2 deg/s). Smaller
    /// priors make the filter trust a gyro that drifts 0.2 deg/s from the first second.
    double accel_bias_sigma_mps2 = 0.157;
    double gyro_bias_sigma_radps = 3.49e-3;
    double position_sigma_m = 0.02;  ///< start pose: known, not exact
    double velocity_sigma_mps = 0.05;
    double attitude_sigma_deg = 0.05;
};

/// secant_plus's measurement model: wire point-to-curve and tower point-to-plane residuals.
struct WireAidConfig {
    double range_noise_sigma_m = 0.03;  ///< VLP-16 range accuracy (1 sigma)
    double beam_divergence_mrad = 3.0;  ///< footprint sigma = range * divergence / 2
    double wire_end_margin_m = 10.0;    ///< points this close to a curve end are tower steel
    double wire_gate_chi2 = 13.8;       ///< 2 dof, 99.9 %
    double plane_gate_chi2 = 10.8;      ///< 1 dof, 99.9 %
    double plane_radius_m = 1.0;        ///< neighbours of a tower point for its plane
    /// The sensor's vertical angle between adjacent lasers (VLP-16: 2 deg). A tower search's
    /// best must be explained by points of more than one laser: one ring's returns (a ground
    /// line beside a footing, a horizontal member) fit a tower's lowest bracing anywhere.
    double ring_spacing_deg = 2.0;
    /// A map plane tilted less than this from level (ground, a cross-arm's chord) constrains the
    /// height only: its horizontal information is its slope times its vertical one, so any
    /// vertical error not modelled per point (grazing returns, the survey's height error, the
    /// wires' sag) moves the horizontal estimate by that error over the slope (5 cm at 2 deg
    /// is 1.4 m). 0: every plane as fitted.
    double level_plane_deg = 10.0;
    /// The cloud outside the tower boxes (ground, vegetation, clutter of a `full` map) constrains
    /// the height only, whatever its local tilt: its slopes are gentle or its surfaces porous,
    /// and a sampled world's farmland (110 kV, 443 m spans, `full` map) drifted 115 m across
    /// the span on them with sigma 6 cm (0.45 m height only, 0.98 m on the `paper` map).
    bool cloud_height_only = true;
    int plane_min_neighbours = 6;
    double plane_max_eigen_ratio = 0.1;  ///< lambda_min / lambda_mid above: not planar
    int max_wire_points = 2000;          ///< per scan
    int max_tower_points = 1000;         ///< per scan
    double huber_k = 1.345;              ///< Huber threshold on the whitened residual
    /// Common map error of each wire (a 3-D offset shared by all its points): the built maps'
    /// wire curves are 0.09-0.17 m mean off the true catenaries (map_stats.json
    /// error_vs_truth_mean_m), and pieces of one conductor count once each. 0.1 left the demo's
    /// position NEES at 3.6 per dof (with cloud_sigma_m 0.03), 0.15 at 2.9.
    double map_sigma_m = 0.15;
    /// The same for the tower cloud, per tower box and for the rest of the cloud: the mapping
    /// pose noise (demo: 0.02 m, 0.05 deg at ~30 m) averaged over the mapping frames. 0.05 m
    /// put the demo's NEES at 6.6, 0.1 at 4.9 (the towers' along-span fix then too weak).
    double cloud_sigma_m = 0.03;
    /// true: each offset persists between scans, a Schmidt consider parameter whose
    /// cross-covariance with the state the filter carries (Schmidt 1966; Simon 2006, 7.5);
    /// false: drawn afresh every scan, which 10 Hz averages away (position NEES 15-30 on the
    /// demo).
    bool map_error_persists = true;
    /// Correlation length of a persisting offset along the path flown (first-order
    /// Gauss-Markov in distance; 1e9: constant over the flight).
    double map_error_length_m = 50.0;
    /// A wire's change of shape since mapping, estimated per wire (two states: the mid-curve
    /// amplitudes of a lateral swing and a sag change, zero at the curve's ends). Its prior:
    /// the sag change of a parabola whose conductor is sigma_T warmer, dS = 1.5 a alpha dT
    /// (dS = 3 L dL / (16 S), dL = alpha dT L, S = L^2 / (8 a); no elastic relief, an upper
    /// bound), and a swing (blow-out) of swing_sigma_deg about the chord, S sin(phi) sideways.
    /// Conductor temperatures of two flights on different days differ by load and sun: 15 K
    /// (1 sigma, the default); 0 with swing 0: no shape states (rigid map wires).
    double sag_temperature_sigma_k = 15.0;
    double expansion_per_k = 19.3e-6;  ///< ACSR (steel shield wires: 11.5e-6, covered)
    /// Blow-out sigma: 10 m/s across ACSR 240/40 swings it by ~8 deg (atan(drag / weight)).
    double swing_sigma_deg = 5.0;
    /// Random walk of the shape states [m/sqrt(s)]: temperature drift and slow sway.
    double shape_walk_m_per_sqrt_s = 0.01;
    /// Prior correlation of the wires' shapes (one line's conductors share the weather and, per
    /// circuit, the current): vertical rho s_k s_j, swings rho cos(yaw_k - yaw_j) s_k s_j.
    /// Considered shapes need it: independent, a long span's dozen wires would average their
    /// common sag change away and the filter would trust a vertical it does not have.
    /// Estimated shapes fare worse with it: one wind swings spans of different headings
    /// differently, beyond cos(dyaw) (docs/methods.md, secant_plus).
    double shape_correlation = 0.9;
    /// true: the shapes are Schmidt consider parameters — their uncertainty widens the gates
    /// and enters the covariance (the filter knows a wire's slope may have changed), but they
    /// are never estimated; false: estimated with the state. Estimated, a shape learnt where a
    /// span's bump is small can absorb the map's own tilt errors and be trusted over the rest
    /// of the span (docs/methods.md, secant_plus; docs/results/ablations.md measures both).
    bool consider_shapes = true;
};

/// secant_plus: tightly coupled wire-aided error-state Kalman filter (Sola 2017) with an
/// iterated update per scan (FAST-LIO2).
struct SecantPlusLocalizerConfig {
    EskfNoiseConfig imu;
    WireAidConfig measurement;
    ScanConfig scan = defaults::SecantPlusScan();
    int max_iterations = 5;       ///< IEKF re-linearisations
    double convergence_m = 1e-3;  ///< stop when the step is below both
    double convergence_deg = 0.01;
    double degenerate_eigenvalue = 100.0;  ///< information eigenvalue below: kDegraded
    double lost_after_s = 2.0;             ///< nothing matched this long: kLost
    MapErrorConfig map_error;
};

/// lio's measurement: point-to-plane residuals of the scan against planes fitted to the k
/// nearest points of the prior map's cloud (FAST-LIO2, Xu et al. 2022, Sec. IV-C).
struct LioMatchConfig {
    /// The map cloud (PriorMap::Cloud: `paper` towers plus sampled wire curves, `full` every
    /// mapping point) downsampled once; FAST-LIO2's filter_size_map is 0.5 m.
    double map_voxel_m = 0.5;
    double wire_spacing_m = 0.5;  ///< `paper`: the wire curves sampled this often (as gicp)
    int plane_neighbours = 5;     ///< k (FAST-LIO2's NUM_MATCH_POINTS)
    /// The k-th neighbour farther than this: no plane (FAST-LIO2: 5 m^2 squared distance).
    double max_neighbour_distance_m = 2.2;
    /// A neighbour farther than this from the fitted plane: not a plane (FAST-LIO2: 0.1 m).
    double plane_tolerance_m = 0.1;
    double range_noise_sigma_m = 0.03;  ///< VLP-16 range accuracy (1 sigma)
    double beam_divergence_mrad = 3.0;  ///< footprint sigma = range * divergence / 2
    /// Per-point error of the map cloud: the survey-grade mapping trajectory's 0.03 m.
    double map_sigma_m = 0.03;
    double gate_chi2 = 10.8;  ///< 1 dof, 99.9 %, on the predicted residual covariance
    double huber_k = 1.345;   ///< Huber threshold on the whitened residual
};

/// The start hold, found in the IMU data as the other IMU methods find it (motion.hpp): while
/// it lasts the filter takes zero velocity (ZUPT) and zero rate (the gyro reads its bias).
struct LioHoldConfig {
    bool detect = true;
    double min_still_s = 1.0;  ///< shorter holds are not used
    double still_spread_ratio = 3.0;
    /// The detector's 5-sigma test over 0.25 s misses accelerations below ~0.03 m/s^2 for at
    /// most 0.25 s: < 0.01 m/s of velocity.
    double zupt_sigma_mps = 0.01;
};

/// lio: a FAST-LIO2-style tightly coupled LiDAR-inertial odometry on the prior map: the
/// error-state filter of secant_plus (eskf.hpp), scans deskewed by back-propagation, an
/// iterated update with point-to-plane residuals, no wire model and no map building.
struct LioLocalizerConfig {
    EskfNoiseConfig imu;
    LioMatchConfig measurement;
    LioHoldConfig hold;
    ScanConfig scan = defaults::LioScan();
    int max_iterations = 4;       ///< IEKF iterations (FAST-LIO2's default NUM_MAX_ITERATIONS)
    double convergence_m = 1e-3;  ///< a step below both has converged (FAST-LIO2: 0.001)
    double convergence_deg = 0.05;
    double degenerate_eigenvalue = 100.0;  ///< information eigenvalue below: kDegraded
    double lost_after_s = 2.0;             ///< no plane matched this long: kLost
    MapErrorConfig map_error;
};

/// Any method's config; the alternative picks the method.
using MethodConfig =
    std::variant<CsmLocalizerConfig, ImuCsmLocalizerConfig, NdtLocalizerConfig, GicpLocalizerConfig,
                 SecantLocalizerConfig, SecantPlusLocalizerConfig, LioLocalizerConfig>;

/// Method `name`'s defaults ("csm", "imu_csm", "ndt", "gicp", "secant", "secant_plus", "lio");
/// throws config::ConfigError on an unknown name.
MethodConfig DefaultConfig(const std::string& name);

/// The method name of a config ("csm" for a CsmLocalizerConfig, ...).
std::string MethodName(const MethodConfig& config);

}  // namespace spanbench::localizer
