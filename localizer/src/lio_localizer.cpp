// lio: FAST-LIO2's iterated error-state filter on the prior map's cloud.
#include "lio_localizer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "method_common.hpp"
#include "methods.hpp"

namespace spanbench::localizer {
namespace {

// The start-hold detector of the IMU-aided predictions (motion.hpp), with lio's IMU model.
MotionConfig HoldDetector(const LioLocalizerConfig& c) {
    MotionConfig m;
    m.use_imu = true;
    m.gravity_mps2 = c.imu.gravity_mps2;
    m.bias.static_init = c.hold.detect;
    m.bias.min_still_s = c.hold.min_still_s;
    m.bias.still_spread_ratio = c.hold.still_spread_ratio;
    m.bias.online = false;
    m.bias.gyro_noise_density = c.imu.gyroscope_noise_density;
    m.bias.gyro_random_walk = c.imu.gyroscope_random_walk;
    m.bias.accel_noise_density = c.imu.accelerometer_noise_density;
    m.bias.turn_on_sigma_dps = c.imu.gyro_bias_sigma_radps * 180.0 / M_PI;
    return m;
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = p;
    return T;
}

}  // namespace

LioLocalizer::LioLocalizer(const LioLocalizerConfig& config, const PriorMap& map,
                           const LocalizerInit& init)
    : config_(config),
      map_(map, config.measurement),
      T_imu_lidar_(init.T_imu_lidar),
      eskf_(config.imu, StartState(init), init.t0),
      hold_(HoldDetector(config), init),
      last_match_t_(init.t0) {
    held_.t = init.t0;
    held_.accel = eskf_.x().R.transpose() * Eigen::Vector3d(0, 0, config.imu.gravity_mps2);
}

FrameResult LioLocalizer::process(const LidarFrame& frame, const std::vector<ImuSample>& imu) {
    const Stopwatch watch;
    for (const ImuSample& s : imu) buffer_.push_back(s);
    hold_.AddImu(imu);
    const double t_end = frame.t_start + FrameDuration(frame);
    PropagateTo(frame.t_start);
    const NominalState start_prior = eskf_.x();
    const SweepDeskew sweep = PropagateSweep(t_end);
    HoldUpdates(t_end, imu);
    const NominalState end_prior = eskf_.x();
    const std::vector<LioPoint> pts = Prepare(frame, sweep);
    LioUpdateResult u;
    u.x = eskf_.x();
    u.P = eskf_.P();
    if (static_cast<int>(pts.size()) >= config_.scan.min_points) {
        u = LioUpdate(eskf_.x(), eskf_.P(), pts, map_,
                      {config_.measurement, config_.max_iterations, config_.convergence_m,
                       config_.convergence_deg * M_PI / 180.0});
        eskf_.Set(u.x, u.P);
    }
    FrameResult out;
    if (u.matched > 0) last_match_t_ = frame.t_start;
    Report(start_prior, end_prior, u, &out);
    if (static_cast<int>(pts.size()) < config_.scan.min_points) {
        out.status = Status::kLost;  // no usable points, as every method
    } else if (u.matched == 0) {
        out.status = frame.t_start - last_match_t_ > config_.lost_after_s ? Status::kLost
                                                                          : Status::kDegraded;
    } else {
        out.status = out.weakest_eigenvalue < config_.degenerate_eigenvalue ? Status::kDegraded
                                                                            : Status::kOk;
    }
    out.score = pts.empty() ? 0.0 : double(u.matched) / double(pts.size());
    out.iterations = u.iterations;
    hold_.Correct(frame.t_start, out.T_map_lidar);  // lets the detector drop old samples
    out.wall_ms = watch.ms();
    return out;
}

// Consumes the buffered samples up to t.
void LioLocalizer::PropagateTo(double t) {
    if (!has_held_ && !buffer_.empty()) {  // the first reading holds back to t0
        held_ = buffer_.front();
        has_held_ = true;
    }
    while (!buffer_.empty() && buffer_.front().t <= t) {
        eskf_.Propagate(Midpoint(held_, buffer_.front()), buffer_.front().t);
        held_ = buffer_.front();
        buffer_.pop_front();
    }
    eskf_.Propagate(held_, t);
}

SweepDeskew LioLocalizer::PropagateSweep(double t_end) {
    std::vector<SweepPose> poses;
    const Eigen::Vector3d g = eskf_.gravity();
    while (!buffer_.empty() && buffer_.front().t <= t_end) {
        const ImuSample m = Midpoint(held_, buffer_.front());
        poses.push_back(SweepPoseOf(eskf_.x(), m.gyro, m.accel, g, eskf_.t()));
        eskf_.Propagate(m, buffer_.front().t);
        held_ = buffer_.front();
        buffer_.pop_front();
    }
    poses.push_back(SweepPoseOf(eskf_.x(), held_.gyro, held_.accel, g, eskf_.t()));
    eskf_.Propagate(held_, t_end);
    poses.push_back(SweepPoseOf(eskf_.x(), held_.gyro, held_.accel, g, eskf_.t()));
    return SweepDeskew(std::move(poses));
}

// Held still: the velocity is zero (ZUPT) and the gyro reads its bias (zero rate); the rate's
// noise is the gyro's white noise averaged over the frame's samples.
void LioLocalizer::HoldUpdates(double t_end, const std::vector<ImuSample>& imu) {
    held_frame_ = config_.hold.detect && hold_.Held(t_end);
    if (!held_frame_) return;
    NominalState x = eskf_.x();
    Matrix15d P = eskf_.P();
    Eigen::Matrix<double, 3, 15> H = Eigen::Matrix<double, 3, 15>::Zero();
    H.block<3, 3>(0, eskf::kV).setIdentity();
    const double zv = config_.hold.zupt_sigma_mps * config_.hold.zupt_sigma_mps;
    LinearUpdate<3>(H, -x.v, Eigen::Matrix3d::Identity() * zv, &x, &P);
    if (imu.size() >= 2 && imu.back().t > imu.front().t) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const ImuSample& s : imu) mean += s.gyro;
        mean /= double(imu.size());
        const double T = (imu.back().t - imu.front().t) * double(imu.size()) / (imu.size() - 1.0);
        const double gd = config_.imu.gyroscope_noise_density;
        H.setZero();
        H.block<3, 3>(0, eskf::kBg).setIdentity();
        LinearUpdate<3>(H, mean - x.bg, Eigen::Matrix3d::Identity() * (gd * gd / T), &x, &P);
    }
    eskf_.Set(x, P);
}

// Cropped in range, deskewed into the IMU frame at the sweep's end, downsampled, thinned to
// the point budget.
std::vector<LioPoint> LioLocalizer::Prepare(const LidarFrame& frame,
                                            const SweepDeskew& sweep) const {
    const ScanConfig& sc = config_.scan;
    std::vector<Eigen::Vector3f> body;
    body.reserve(frame.points.size());
    for (const LidarPoint& lp : frame.points) {
        const double r = lp.p.norm();
        if (r < sc.min_range_m || r > sc.max_range_m) continue;
        const Eigen::Vector3d b = T_imu_lidar_ * lp.p.cast<double>();
        body.push_back(sweep.ToEnd(frame.t_start + lp.time_s, b).cast<float>());
    }
    const std::vector<Eigen::Vector3f> pts = VoxelDownsample(body, sc.voxel_m);
    std::vector<LioPoint> out;
    const double stride = std::max(1.0, double(pts.size()) / sc.max_points);
    const Eigen::Vector3d origin = T_imu_lidar_.translation();
    for (double i = 0; i < double(pts.size()); i += stride) {
        const Eigen::Vector3d p = pts[std::size_t(i)].cast<double>();
        out.push_back({p, LioPointVariance(config_.measurement, (p - origin).norm())});
    }
    return out;
}

// T_map_lidar at the frame's start: the sweep's end posterior moved back by the IMU's motion
// over the sweep (the prior's), T_s = T_e (T_e,prior^-1 T_s,prior). Its covariance and
// information follow with that motion held exact: dp_s = dp_e - R_e [dp]x dtheta_e,
// dtheta_s = dR^T dtheta_e; then, as secant_plus, for the lidar pose with a map-frame rotation
// error: e_L = J dx, J = [I, -R [t_il]x; 0, R].
void LioLocalizer::Report(const NominalState& start_prior, const NominalState& end_prior,
                          const LioUpdateResult& u, FrameResult* out) const {
    const NominalState& x = eskf_.x();
    const Eigen::Isometry3d dT =
        Pose(end_prior.R, end_prior.p).inverse() * Pose(start_prior.R, start_prior.p);
    const Eigen::Isometry3d T_map_imu = Pose(x.R, x.p) * dT;
    out->T_map_lidar = T_map_imu * T_imu_lidar_;
    Matrix6d A = Matrix6d::Zero();
    A.topLeftCorner<3, 3>().setIdentity();
    A.topRightCorner<3, 3>() = -x.R * Skew(dT.translation());
    A.bottomRightCorner<3, 3>() = dT.rotation().transpose();
    Matrix6d J = Matrix6d::Zero();
    J.topLeftCorner<3, 3>().setIdentity();
    J.topRightCorner<3, 3>() = -T_map_imu.rotation() * Skew(T_imu_lidar_.translation());
    J.bottomRightCorner<3, 3>() = T_map_imu.rotation();
    ReportPoseCovariance(J * A, PoseBlock(eskf_.P()), u.information, config_.map_error, out);
}

std::unique_ptr<Localizer> MakeLioLocalizer(const LioLocalizerConfig& config, const PriorMap& map,
                                            const LocalizerInit& init) {
    return std::make_unique<LioLocalizer>(config, map, init);
}

}  // namespace spanbench::localizer
