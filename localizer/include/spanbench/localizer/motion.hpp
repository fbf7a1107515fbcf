// Motion prediction shared by every method: gyro integration (or constant velocity without an
// IMU), accelerometer-integrated velocity, and a tilt-corrected IMU attitude.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <vector>

#include "spanbench/localizer/imu_bias.hpp"
#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

struct MotionConfig {
    bool use_imu = true;              ///< rotation from the gyro; else constant angular velocity
    bool deskew = true;               ///< undo the motion within a revolution
    double velocity_smoothing = 0.5;  ///< weight of the newest finite-difference velocity
    double tilt_gain = 0.0002;  ///< complementary-filter gain per IMU sample (25 s at 200 Hz):
                                ///< forward acceleration tilts the apparent vertical
    double tilt_accel_tolerance_mps2 = 0.5;  ///< use accel only when |f| is this close to g
    /// The tilt reference is the specific force less the linear acceleration estimated from
    /// the velocity estimate's change (f - a = g): speed ramps then do not tilt the vertical.
    bool tilt_compensates_acceleration = false;
    double gravity_mps2 = 9.80665;
    /// With use_imu: the velocity is propagated by the accelerometer (gravity removed with the
    /// tilt-corrected attitude) and the translation predicted by integrating it twice; each
    /// correction feeds back accel_velocity_gain * (position residual) / dt into the velocity.
    /// Off: constant velocity from the corrected poses.
    bool accel_velocity = false;
    double accel_velocity_gain = 0.02;
    /// With use_imu: static alignment over the start hold and the online gyro-bias estimate.
    ImuBiasConfig bias;
};

/// Tracks the last corrected pose and predicts the motion from it. Times are absolute [s].
class MotionModel {
  public:
    MotionModel(const MotionConfig& config, const LocalizerInit& init);

    /// Appends IMU samples (in time order); ignored when use_imu is off.
    void AddImu(const std::vector<ImuSample>& samples);
    /// Predicted T_map_lidar at time t >= the last corrected time.
    Eigen::Isometry3d Predict(double t) const;
    /// Lidar motion from t_a to t_b: T_lidar(t_a)_lidar(t_b).
    Eigen::Isometry3d Relative(double t_a, double t_b) const;
    /// True when the IMU attitude (roll/pitch from accel, Sec. V's IMU aid) is usable.
    bool HasAttitude() const { return use_imu() && !history_.empty(); }
    /// R_map_lidar from the tilt-corrected IMU attitude at time t (nearest sample).
    Eigen::Matrix3d Attitude(double t) const;
    /// Sets the estimate at time t; updates the velocity.
    void Correct(double t, const Eigen::Isometry3d& T_map_lidar);
    /// An absolute rotation fit at time t (a scan-to-map alignment, a key frame's yaw, a scan
    /// match's yaw): its residual against the gyro since the previous one updates the gyro-bias
    /// estimate, about the map's vertical only when yaw_only. Call before Correct(t, ...).
    void ObserveRotation(double t, const Eigen::Matrix3d& R_map_lidar, bool yaw_only);
    /// The gyro and accelerometer biases removed from the samples (IMU frame).
    const Eigen::Vector3d& gyro_bias() const { return b_gyro_; }
    const Eigen::Vector3d& accel_bias() const { return b_accel_; }
    const GyroBiasFilter& bias_filter() const { return bias_; }
    /// True when t lies in the start hold found in the IMU data so far (one of at least
    /// min_still_s, as far as the samples added tell): the velocity is held at zero then.
    bool Held(double t) const { return still_until_ > init_t0_ && t <= still_until_; }
    /// The static alignment, once the start hold is over (ok false without one).
    const StaticAlignment& alignment() const { return alignment_; }
    /// Moves the estimate at last_time() to T_map_lidar (a key-frame correction after Correct):
    /// the pose jumps, the velocity and angular rate stay as they were.
    void Jump(const Eigen::Isometry3d& T_map_lidar) { T_last_ = T_map_lidar; }

    double last_time() const { return t_last_; }
    const Eigen::Isometry3d& last_pose() const { return T_last_; }
    bool use_imu() const { return config_.use_imu; }
    bool deskew() const { return config_.deskew; }

  private:
    struct State {
        double t;
        Eigen::Quaterniond q_gyro;  ///< pure gyro integration, map <- imu
        Eigen::Quaterniond q_att;   ///< tilt-corrected attitude, map <- imu
        Eigen::Vector3d a_map;      ///< acceleration, gravity removed, held until the next
    };
    Eigen::Quaterniond GyroAt(double t) const;
    /// Velocity change and displacement from t_last_ (velocity v_map_) to t, integrating the
    /// accelerometer; false when the IMU history does not cover the interval.
    bool Integrate(double t, Eigen::Vector3d* dv, Eigen::Vector3d* dp) const;
    bool UsesAccel(double t) const;
    bool Covers(double t_a, double t_b) const;
    /// Running means during the start hold, the alignment at its end; the sample corrected.
    ImuSample Unbiased(const ImuSample& s);
    /// True when the samples from `window_begin` on are not at rest like the ones before.
    bool Moved(std::size_t window_begin) const;
    static constexpr double kHoldWindow_s = 0.25;  ///< motion is looked for over this window

    struct Anchor {
        double t;
        Eigen::Quaterniond q_gyro;  ///< GyroAt(t)
        Eigen::Matrix3d R_map_imu;  ///< the fit
    };

    MotionConfig config_;
    Eigen::Isometry3d T_imu_lidar_;
    std::deque<State> history_;
    ImuSample last_sample_;
    double t_last_;
    Eigen::Isometry3d T_last_;
    Eigen::Vector3d v_map_ = Eigen::Vector3d::Zero();    ///< [m/s]
    Eigen::Vector3d w_lidar_ = Eigen::Vector3d::Zero();  ///< [rad/s], lidar frame
    Eigen::Vector3d a_lin_ = Eigen::Vector3d::Zero();    ///< dv/dt of the last Correct [m/s^2]
    bool has_velocity_;
    bool detecting_;      ///< in a start hold, as far as the IMU tells
    double still_until_;  ///< end of the start hold (t0 without one)
    std::vector<ImuSample> still_samples_;
    std::size_t window_begin_ = 0;  ///< still_samples_ before it are the hold, after it the window
    Eigen::Vector3d hold_gyro_sum_ = Eigen::Vector3d::Zero(),
                    hold_accel_sum_ = Eigen::Vector3d::Zero();
    StaticAlignment alignment_;
    bool aligned_ = false;
    double init_t0_;
    GyroBiasFilter bias_;
    Eigen::Vector3d b_gyro_ = Eigen::Vector3d::Zero(), b_accel_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_map_imu0_;  ///< the known start attitude
    std::optional<Anchor> anchor_;
};

/// ZYX Euler split: R = Rz(yaw) * tilt, tilt = Ry(pitch) Rx(roll).
double YawOf(const Eigen::Matrix3d& R);
Eigen::Matrix3d TiltOf(const Eigen::Matrix3d& R);

}  // namespace spanbench::localizer
