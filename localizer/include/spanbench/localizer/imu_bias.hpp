// What the IMU-aided predictions (imu_csm, secant, ndt, gicp) do about the IMU's biases: a
// static alignment over the samples of a start hold (FAST-LIO2's IMU init; the classic coarse
// alignment, Titterton & Weston, Strapdown Inertial Navigation Technology, §10.2) and an online
// gyro-bias estimate from the corrections' rotations against the integrated gyro.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

/// Defaults: the ADIS16448's Kalibr densities (configs/imus/adis16448.yaml).
struct ImuBiasConfig {
    /// Align over a start hold found in the IMU data (a platform started at rest stays still
    /// until a 0.25 s window's mean or spread leaves the hold's) when it is long enough.
    bool static_init = true;
    double min_still_s = 1.0;  ///< shorter holds are not used
    /// Alignment refused when a gyro or accel axis's sample spread exceeds this multiple of the
    /// noise model's (the platform moved).
    double still_spread_ratio = 3.0;
    bool online = true;                     ///< online gyro-bias estimate
    double gyro_noise_density = 1.6968e-4;  ///< [rad/s/√Hz]
    double gyro_random_walk = 1.9393e-5;    ///< [rad/s²/√Hz] the bias's drift (instability)
    double accel_noise_density = 2.0e-3;    ///< [m/s²/√Hz]
    double turn_on_sigma_dps = 0.2;         ///< bias prior without alignment [deg/s]
    double rotation_noise_deg = 0.06;       ///< σ of one correction's rotation
    double gate_sigma = 3.0;                ///< innovations beyond this many σ are refused
};

/// The coarse alignment of samples taken at rest in a known attitude.
struct StaticAlignment {
    bool ok = false;  ///< false: too few samples or the platform moved
    int samples = 0;
    double duration_s = 0.0;
    Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();          ///< [rad/s], IMU frame
    Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();         ///< [m/s²], IMU frame
    Eigen::Matrix3d gyro_bias_cov = Eigen::Matrix3d::Zero();      ///< of the mean
    Eigen::Vector3d gyro_spread_ratio = Eigen::Vector3d::Zero();  ///< sample σ / model σ
    Eigen::Vector3d accel_spread_ratio = Eigen::Vector3d::Zero();
};

/// At rest the gyro measures its bias and the accelerometer the specific force R_map_imuᵀ·g·ẑ
/// plus its bias (a mounting tilt the attitude does not know is absorbed into it): the means.
StaticAlignment AlignStatic(const std::vector<ImuSample>& samples, const Eigen::Matrix3d& R_map_imu,
                            double gravity_mps2, const ImuBiasConfig& config);

/// Random-walk Kalman filter of the gyro bias (IMU frame). A correction's rotation over dt
/// against the gyro integrated with the estimate removed, r = Log(R_gyroᵀ R_fit) ≈ −(b − b̂)·dt,
/// measures b − b̂ = −r/dt with variance 2σ_rot²/dt² + σ_gd²/dt per axis; the bias drifts by
/// σ_bw²·dt between them. In steady state it is a first-order filter with time constant
/// τ = √(R_c/σ_bw²), R_c = 2σ_rot²/dt: ≈ 200 s at 10 Hz for the defaults.
class GyroBiasFilter {
  public:
    explicit GyroBiasFilter(const ImuBiasConfig& config);
    void Set(const Eigen::Vector3d& bias, const Eigen::Matrix3d& covariance);
    /// `axes` (rows, unit vectors in the IMU frame): the directions r measures (all three, or
    /// the map's vertical for a yaw fit). False when refused by the gate (nothing changes but
    /// the drift of the covariance).
    bool Update(const Eigen::Vector3d& r, double dt, const Eigen::MatrixX3d& axes);
    const Eigen::Vector3d& bias() const { return b_; }
    const Eigen::Matrix3d& covariance() const { return P_; }
    /// The steady-state time constant for corrections every dt [s].
    double TimeConstant(double dt) const;

  private:
    ImuBiasConfig config_;
    Eigen::Vector3d b_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d P_;
};

}  // namespace spanbench::localizer
