// The error-state Kalman filter of Sola (2017), Sec. 5-6: nominal state (p, v, q, a_b, w_b) of
// the IMU in the map frame, a 15-dim error state with a local attitude error
// (R_true = R Exp(dtheta)), gravity fixed along -z.
#pragma once

#include <Eigen/Geometry>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

using Matrix15d = Eigen::Matrix<double, 15, 15>;
using Vector15d = Eigen::Matrix<double, 15, 1>;
/// Cross-covariance of the 15 error states with a filter's consider parameters.
using Matrix15Xd = Eigen::Matrix<double, 15, Eigen::Dynamic>;

/// Error-state block offsets.
namespace eskf {
constexpr int kP = 0, kV = 3, kTheta = 6, kBa = 9, kBg = 12;
}

struct NominalState {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< IMU position in the map [m]
    Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< [m/s]
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< R_map_imu
    Eigen::Vector3d ba = Eigen::Vector3d::Zero();     ///< accelerometer bias [m/s^2]
    Eigen::Vector3d bg = Eigen::Vector3d::Zero();     ///< gyro bias [rad/s]

    /// x (+) dx: Sola eq. (283) with the local attitude error.
    NominalState Plus(const Vector15d& dx) const;
    /// The dx with other = this (+) dx.
    Vector15d Minus(const NominalState& other) const;
};

/// The (dp, dtheta) blocks of the 15 error states' covariance: the pose's, position first.
Eigen::Matrix<double, 6, 6> PoseBlock(const Matrix15d& P);
/// The IMU's state at the known start pose (T_map_lidar0, the extrinsic) and start velocity.
NominalState StartState(const LocalizerInit& init);
/// The reading held over [a.t, b.t]: the two samples' mean (the midpoint rule), stamped b.t.
ImuSample Midpoint(const ImuSample& a, const ImuSample& b);

Eigen::Matrix3d Skew(const Eigen::Vector3d& w);
Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& w);
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R);
/// Right Jacobian of SO(3) (Sola 2017 eq. (183)).
Eigen::Matrix3d RightJacobianSO3(const Eigen::Vector3d& w);

/// One step of the nominal kinematics over dt with held readings, Sola eq. (260).
NominalState IntegrateNominal(const NominalState& x, const Eigen::Vector3d& gyro,
                              const Eigen::Vector3d& accel, const Eigen::Vector3d& gravity,
                              double dt);
/// The error-state transition F_x of that step, Sola eq. (269), exact to first order (with the
/// dt^2/2 terms of the position and the right Jacobian of the gyro-bias term).
Matrix15d ErrorTransition(const NominalState& x, const Eigen::Vector3d& gyro,
                          const Eigen::Vector3d& accel, double dt);
/// The discrete process noise F_i Q_i F_i^T of Sola eq. (270)-(271), densities in Kalibr units.
Matrix15d ProcessNoise(const EskfNoiseConfig& noise, double dt);

/// Nominal state and covariance propagated with every IMU sample. Optionally with
/// `consider_dims` Schmidt consider parameters (Schmidt 1966; Simon, Optimal State Estimation,
/// 2006, Sec. 7.5): never estimated, each a stationary first-order Gauss-Markov process in the
/// distance travelled (correlation length `consider_length_m`, Simon Sec. 7.2 for coloured
/// noise); only their cross-covariance C with the error state is kept,
/// C <- exp(-|v| dt / length) F C at each step (their own covariance is the caller's).
/// `estimated_dims` more columns of C follow: the caller's own persistent states (C <- F C).
class Eskf {
  public:
    Eskf(const EskfNoiseConfig& noise, const NominalState& x0, double t0, int consider_dims = 0,
         double consider_length_m = 1e300, int estimated_dims = 0);

    /// Propagates to time t with the held reading `last` (zero-order hold from the current time).
    void Propagate(const ImuSample& last, double t);
    /// Sets the posterior.
    void Set(const NominalState& x, const Matrix15d& P);
    /// Sets the posterior with its cross-covariance to the consider parameters.
    void Set(const NominalState& x, const Matrix15d& P, const Matrix15Xd& C);

    const NominalState& x() const { return x_; }
    const Matrix15d& P() const { return P_; }
    const Matrix15Xd& C() const { return C_; }
    double t() const { return t_; }
    Eigen::Vector3d gravity() const { return {0.0, 0.0, -noise_.gravity_mps2}; }

  private:
    EskfNoiseConfig noise_;
    NominalState x_;
    Matrix15d P_;
    Matrix15Xd C_;  ///< cross-covariance with the consider parameters
    double consider_length_;
    int consider_dims_;
    double t_;
};

}  // namespace spanbench::localizer
