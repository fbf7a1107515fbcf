// Motion prediction from the gyro (or constant velocity) and a tilt-corrected IMU attitude.
#include "spanbench/localizer/motion.hpp"

#include <algorithm>
#include <cmath>

namespace spanbench::localizer {
namespace {

Eigen::Quaterniond ExpQ(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-12) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

Eigen::Vector3d LogR(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

}  // namespace

MotionModel::MotionModel(const MotionConfig& config, const LocalizerInit& init)
    : config_(config),
      T_imu_lidar_(init.T_imu_lidar),
      t_last_(init.t0),
      T_last_(init.T_map_lidar0),
      v_map_(init.v_map0),
      has_velocity_(init.v_map0.squaredNorm() > 0.0),
      // The start hold is found in the IMU data (a platform started at rest, by its known
      // start velocity): still until the latest samples leave the hold's statistics.
      detecting_(config.use_imu && config.bias.static_init && init.v_map0.norm() < 0.05),
      still_until_(init.t0),
      aligned_(!detecting_),
      init_t0_(init.t0),
      bias_(config.bias),
      R_map_imu0_(init.T_map_lidar0.rotation() * init.T_imu_lidar.rotation().transpose()) {}

bool MotionModel::Moved(std::size_t window_begin) const {
    // The trailing window's mean against the hold's before it, per axis, in units of the noise
    // model's standard error of the difference; and the window's own spread.
    const std::size_t nh = window_begin, n = still_samples_.size() - window_begin;
    if (n < 10) return false;
    const double T = still_samples_.back().t - still_samples_[window_begin].t;
    const double rate = (n - 1.0) / std::max(T, 1e-9);
    const double sg = config_.bias.gyro_noise_density * std::sqrt(rate);
    const double sa = config_.bias.accel_noise_density * std::sqrt(rate);
    Eigen::Vector3d wg = Eigen::Vector3d::Zero(), wa = Eigen::Vector3d::Zero();
    for (std::size_t i = window_begin; i < still_samples_.size(); ++i) {
        wg += still_samples_[i].gyro, wa += still_samples_[i].accel;
    }
    wg /= double(n), wa /= double(n);
    // At rest the gyro reads its bias (within 5 turn-on sigmas) and the accelerometer gravity
    // (within 1 m/s^2, some 100 mg, far beyond a MEMS bias): a steady turn or climb is motion
    // however still its readings are.
    if (wg.norm() > 5.0 * config_.bias.turn_on_sigma_dps * M_PI / 180.0) return true;
    if (std::abs(wa.norm() - config_.gravity_mps2) > 1.0) return true;
    // 5 standard errors: the test runs at every sample on six axes, for as long as the hold
    // lasts; at 5 sigma a still platform is taken for moving about once in 10^5 windows.
    if (nh < 10) return false;  // no hold yet to compare the window with
    const double k = 5.0 * std::sqrt(1.0 / n + 1.0 / nh);
    if (((wg - hold_gyro_sum_ / double(nh)).array().abs() > k * sg).any()) return true;
    if (((wa - hold_accel_sum_ / double(nh)).array().abs() > k * sa).any()) return true;
    const std::vector<ImuSample> window(still_samples_.begin() + window_begin,
                                        still_samples_.end());
    const StaticAlignment w = AlignStatic(window, R_map_imu0_, config_.gravity_mps2, config_.bias);
    return !w.ok;
}

ImuSample MotionModel::Unbiased(const ImuSample& s) {
    if (detecting_) {
        still_samples_.push_back(s);
        // Samples older than the window join the hold.
        while (window_begin_ < still_samples_.size() &&
               still_samples_[window_begin_].t < s.t - kHoldWindow_s) {
            hold_gyro_sum_ += still_samples_[window_begin_].gyro;
            hold_accel_sum_ += still_samples_[window_begin_].accel;
            ++window_begin_;
        }
        if (!Moved(window_begin_)) {
            // Predicted with the running means from the first sample (a start at rest): of
            // the hold before the window once there is one (a take-off's first, small
            // accelerations stay out of them), of every sample before. Held at zero velocity
            // once the hold lasts min_still_s (the start of a take-off looks still a moment).
            if (s.t - still_samples_.front().t >= config_.bias.min_still_s) still_until_ = s.t;
            Eigen::Vector3d g = hold_gyro_sum_, a = hold_accel_sum_;
            std::size_t n = window_begin_;
            if (n < 3) {
                g.setZero(), a.setZero(), n = still_samples_.size();
                for (const ImuSample& x : still_samples_) g += x.gyro, a += x.accel;
            }
            if (n >= 3) {
                b_gyro_ = g / double(n);
                b_accel_ = a / double(n) - R_map_imu0_.transpose() *
                                               Eigen::Vector3d(0.0, 0.0, config_.gravity_mps2);
            }
        } else {
            // It moved within the window: the hold is what came before.
            detecting_ = false;
            aligned_ = true;
            const std::vector<ImuSample> hold(still_samples_.begin(),
                                              still_samples_.begin() + window_begin_);
            alignment_ = AlignStatic(hold, R_map_imu0_, config_.gravity_mps2, config_.bias);
            alignment_.ok = alignment_.ok && alignment_.duration_s >= config_.bias.min_still_s;
            if (alignment_.ok) {
                b_gyro_ = alignment_.gyro_bias, b_accel_ = alignment_.accel_bias;
                bias_.Set(b_gyro_, alignment_.gyro_bias_cov);
                still_until_ = s.t;  // held until the motion was seen
            } else {
                b_gyro_.setZero(), b_accel_.setZero();  // too short: the filter's prior
                still_until_ = init_t0_;
            }
            still_samples_.clear();
        }
    }
    return {s.t, s.gyro - b_gyro_, s.accel - b_accel_};
}

void MotionModel::AddImu(const std::vector<ImuSample>& samples) {
    if (!config_.use_imu) return;
    const Eigen::Matrix3d R_il = T_imu_lidar_.rotation();
    const Eigen::Vector3d g(0.0, 0.0, config_.gravity_mps2);
    for (const ImuSample& raw : samples) {
        if (!history_.empty() && !(raw.t > history_.back().t)) continue;
        const ImuSample s = Unbiased(raw);
        if (history_.empty()) {
            const Eigen::Quaterniond q(T_last_.rotation() * R_il.transpose());
            history_.push_back({s.t, q, q, q * s.accel - g});
            last_sample_ = s;
            continue;
        }
        const State& prev = history_.back();
        const double dt = s.t - prev.t;
        if (!(dt > 0.0)) continue;
        // Zero-order hold of the previous rate over the interval.
        const Eigen::Quaterniond dq = ExpQ(last_sample_.gyro * dt);
        State next{s.t, (prev.q_gyro * dq).normalized(), (prev.q_att * dq).normalized(),
                   Eigen::Vector3d::Zero()};
        // Tilt correction: pull the measured specific force, less the centripetal acceleration
        // w x v of a turn at the current velocity, towards +z when not otherwise accelerating.
        // With tilt_compensates_acceleration, less the linear acceleration too (f = a - g).
        const Eigen::Vector3d centripetal = (next.q_att * s.gyro).cross(v_map_);
        const Eigen::Vector3d linear =
            config_.tilt_compensates_acceleration ? a_lin_ : Eigen::Vector3d::Zero();
        const Eigen::Vector3d f_map = next.q_att * s.accel - centripetal - linear;
        const double f = f_map.norm();
        if (std::abs(f - config_.gravity_mps2) < config_.tilt_accel_tolerance_mps2 && f > 0.0) {
            const Eigen::Vector3d up = f_map / f;
            const Eigen::Vector3d axis = up.cross(Eigen::Vector3d::UnitZ());
            const double angle = std::atan2(axis.norm(), up.z());
            if (axis.norm() > 1e-12) {
                const Eigen::Quaterniond corr(
                    Eigen::AngleAxisd(config_.tilt_gain * angle, axis.normalized()));
                next.q_att = (corr * next.q_att).normalized();
            }
        }
        next.a_map = next.q_gyro * s.accel - g;
        history_.push_back(next);
        last_sample_ = s;
    }
    while (history_.size() > 2 && history_[1].t < t_last_ - 2.0) history_.pop_front();
}

Eigen::Quaterniond MotionModel::GyroAt(double t) const {
    if (t >= history_.back().t) {
        return history_.back().q_gyro * ExpQ(last_sample_.gyro * (t - history_.back().t));
    }
    if (t <= history_.front().t) return history_.front().q_gyro;
    const auto it = std::lower_bound(history_.begin(), history_.end(), t,
                                     [](const State& s, double x) { return s.t < x; });
    const State& b = *it;
    const State& a = *(it - 1);
    return a.q_gyro.slerp((t - a.t) / (b.t - a.t), b.q_gyro);
}

bool MotionModel::Covers(double t_a, double t_b) const {
    return config_.use_imu && history_.size() >= 2 && history_.front().t <= t_a + 1e-3 &&
           history_.back().t >= t_b - 0.05;
}

bool MotionModel::UsesAccel(double t) const { return config_.accel_velocity && Covers(t_last_, t); }

bool MotionModel::Integrate(double t, Eigen::Vector3d* dv, Eigen::Vector3d* dp) const {
    *dv = Eigen::Vector3d::Zero();
    *dp = Eigen::Vector3d::Zero();
    if (!UsesAccel(t) || t <= t_last_) return UsesAccel(t);
    // Zero-order hold of each sample's acceleration until the next sample (or t).
    auto it = std::upper_bound(history_.begin(), history_.end(), t_last_,
                               [](double x, const State& s) { return x < s.t; });
    if (it != history_.begin()) --it;
    double tau = t_last_;
    for (; it != history_.end() && tau < t; ++it) {
        const auto next = std::next(it);
        const double end = next == history_.end() ? t : std::min(t, next->t);
        const double h = end - tau;
        if (h <= 0.0) continue;
        *dp += (v_map_ + *dv) * h + 0.5 * it->a_map * h * h;
        *dv += it->a_map * h;
        tau = end;
    }
    return true;
}

Eigen::Isometry3d MotionModel::Relative(double t_a, double t_b) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double dt = t_b - t_a;
    if (Covers(t_a, t_b)) {
        const Eigen::Matrix3d R_il = T_imu_lidar_.rotation();
        const Eigen::Matrix3d dR_imu = (GyroAt(t_a).inverse() * GyroAt(t_b)).toRotationMatrix();
        T.linear() = R_il.transpose() * dR_imu * R_il;
    } else {
        T.linear() = ExpQ(w_lidar_ * dt).toRotationMatrix();
    }
    Eigen::Vector3d dv_a, dp_a, dv_b, dp_b;
    if (Integrate(t_a, &dv_a, &dp_a) && Integrate(t_b, &dv_b, &dp_b)) {
        T.translation() = T_last_.rotation().transpose() * (dp_b - dp_a);
    } else {
        T.translation() = T_last_.rotation().transpose() * v_map_ * dt;
    }
    return T;
}

Eigen::Isometry3d MotionModel::Predict(double t) const { return T_last_ * Relative(t_last_, t); }

Eigen::Matrix3d MotionModel::Attitude(double t) const {
    if (history_.empty()) return T_last_.rotation();
    auto it = std::lower_bound(history_.begin(), history_.end(), t,
                               [](const State& s, double x) { return s.t < x; });
    if (it == history_.end()) --it;
    return it->q_att.toRotationMatrix() * T_imu_lidar_.rotation();
}

void MotionModel::Correct(double t, const Eigen::Isometry3d& T_map_lidar) {
    const double dt = t - t_last_;
    const Eigen::Vector3d v_before = v_map_;
    Eigen::Vector3d dv, dp;
    if (dt > 1e-6 && Integrate(t, &dv, &dp)) {
        // Accelerometer-propagated velocity, nudged by the position residual (alpha-beta).
        const Eigen::Vector3d residual = T_map_lidar.translation() - (T_last_.translation() + dp);
        v_map_ += dv + config_.accel_velocity_gain * residual / dt;
        const Eigen::Vector3d w =
            LogR(T_last_.rotation().transpose() * T_map_lidar.rotation()) / dt;
        const double a = has_velocity_ ? config_.velocity_smoothing : 1.0;
        w_lidar_ = (1.0 - a) * w_lidar_ + a * w;
        has_velocity_ = true;
    } else if (dt > 1e-6) {
        const Eigen::Vector3d v = (T_map_lidar.translation() - T_last_.translation()) / dt;
        const Eigen::Vector3d w =
            LogR(T_last_.rotation().transpose() * T_map_lidar.rotation()) / dt;
        const double a = has_velocity_ ? config_.velocity_smoothing : 1.0;
        v_map_ = (1.0 - a) * v_map_ + a * v;
        w_lidar_ = (1.0 - a) * w_lidar_ + a * w;
        has_velocity_ = true;
    }
    if (still_until_ > init_t0_ && t <= still_until_) v_map_.setZero();  // held still: ZUPT
    if (dt > 1e-6) a_lin_ = (v_map_ - v_before) / dt;
    t_last_ = t;
    T_last_ = T_map_lidar;
}

void MotionModel::ObserveRotation(double t, const Eigen::Matrix3d& R_map_lidar, bool yaw_only) {
    if (!config_.use_imu || !config_.bias.online || history_.empty()) return;
    const Anchor now{t, GyroAt(t), R_map_lidar * T_imu_lidar_.rotation().transpose()};
    if (anchor_ && t > anchor_->t && t > still_until_ && !detecting_) {
        // Integrated gyro from the previous fit against this fit, IMU frame.
        const Eigen::Matrix3d R_gyro =
            anchor_->R_map_imu * (anchor_->q_gyro.inverse() * now.q_gyro).toRotationMatrix();
        const Eigen::Vector3d r = LogR(R_gyro.transpose() * now.R_map_imu);
        Eigen::MatrixX3d axes = Eigen::Matrix3d::Identity();
        if (yaw_only) axes = (now.R_map_imu.transpose() * Eigen::Vector3d::UnitZ()).transpose();
        if (bias_.Update(r, t - anchor_->t, axes)) b_gyro_ = bias_.bias();
    }
    anchor_ = now;
}

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Matrix3d TiltOf(const Eigen::Matrix3d& R) {
    return Eigen::AngleAxisd(-YawOf(R), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
}

}  // namespace spanbench::localizer
