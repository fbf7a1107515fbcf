// secant_plus: a tightly coupled wire-aided error-state Kalman filter (Sola 2017) — IMU
// propagation with every sample, deskewing with the filter's own propagation, an iterated
// update per scan against every mapped wire and the tower cloud.
#include "secant_plus_localizer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "method_common.hpp"
#include "methods.hpp"

namespace spanbench::localizer {
namespace {

// Three offset components per map-error group when the map error persists (Schmidt consider
// parameters, carried by the filter); none when it is drawn afresh every scan or is zero.
int ConsiderDims(const SecantPlusLocalizerConfig& c, const MapFeatures& map) {
    const WireAidConfig& m = c.measurement;
    const bool consider = m.map_error_persists && (m.map_sigma_m > 0.0 || m.cloud_sigma_m > 0.0);
    return consider ? 3 * map.groups() : 0;
}

}  // namespace

SecantPlusLocalizer::SecantPlusLocalizer(const SecantPlusLocalizerConfig& config,
                                         const PriorMap& map, const LocalizerInit& init)
    : config_(config),
      features_(map, config.measurement),
      T_imu_lidar_(init.T_imu_lidar),
      eskf_(config.imu, StartState(init), init.t0, ConsiderDims(config, features_),
            config.measurement.map_error_length_m, 2 * int(features_.shape_prior.size())),
      shapes_(ShapeStates::Prior(features_, config.measurement, ConsiderDims(config, features_))),
      last_match_t_(init.t0) {
    held_.t = init.t0;
    held_.accel = eskf_.x().R.transpose() * Eigen::Vector3d(0, 0, config.imu.gravity_mps2);
}

FrameResult SecantPlusLocalizer::process(const LidarFrame& frame,
                                         const std::vector<ImuSample>& imu) {
    const Stopwatch watch;
    for (const ImuSample& s : imu) buffer_.push_back(s);
    DriftShapes(frame.t_start);
    PropagateTo(frame.t_start);
    const std::vector<BodyPoint> pts = PrepareBody(frame);
    FrameResult out;
    UpdateResult u;
    u.x = eskf_.x();
    u.P = eskf_.P();
    if (static_cast<int>(pts.size()) >= config_.scan.min_points) {
        u = IteratedUpdate(eskf_.x(), eskf_.P(), eskf_.C(), shapes_, pts, features_,
                           {config_.measurement, config_.max_iterations, config_.convergence_m,
                            config_.convergence_deg * M_PI / 180.0});
        eskf_.Set(u.x, u.P, u.C);
        shapes_ = std::move(u.shapes);
    }
    const int matched = u.wire_points + u.tower_points;
    if (matched > 0) last_match_t_ = frame.t_start;
    Report(u, &out);
    if (static_cast<int>(pts.size()) < config_.scan.min_points) {
        out.status = Status::kLost;  // no usable points, as every method
    } else if (matched == 0) {
        out.status = frame.t_start - last_match_t_ > config_.lost_after_s ? Status::kLost
                                                                          : Status::kDegraded;
    } else {
        out.status = out.weakest_eigenvalue < config_.degenerate_eigenvalue ? Status::kDegraded
                                                                            : Status::kOk;
    }
    out.score = pts.empty() ? 0.0 : double(matched) / double(pts.size());
    out.iterations = u.iterations;
    out.wall_ms = watch.ms();
    return out;
}

// The shapes' random walk to time t, and the decay of their cross-covariance with the consider
// offsets (first-order Gauss-Markov in the distance flown, as the filter's C).
void SecantPlusLocalizer::DriftShapes(double t) {
    const double dt = std::max(0.0, t - eskf_.t());
    const double walk = config_.measurement.shape_walk_m_per_sqrt_s;
    const Eigen::Index cc = shapes_.consider_cols, n = shapes_.P.rows() - cc;
    if (n == 0) return;
    shapes_.P.bottomRightCorner(n, n).diagonal().array() += walk * walk * dt;
    const double decay =
        std::exp(-eskf_.x().v.norm() * dt / config_.measurement.map_error_length_m);
    shapes_.P.topRightCorner(cc, n) *= decay;
    shapes_.P.bottomLeftCorner(n, cc) *= decay;
}

// Consumes the buffered samples up to t.
void SecantPlusLocalizer::PropagateTo(double t) {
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

// The nominal IMU poses from t_start over the buffered samples (the revolution).
std::vector<SecantPlusLocalizer::StampedImuPose> SecantPlusLocalizer::Revolution(
    double t_start) const {
    std::vector<StampedImuPose> poses;
    NominalState x = eskf_.x();
    poses.push_back({t_start, x.R, x.p});
    ImuSample held = held_;
    double t = t_start;
    for (const ImuSample& s : buffer_) {
        if (s.t <= t) continue;
        const ImuSample m = Midpoint(held, s);
        x = IntegrateNominal(x, m.gyro, m.accel, eskf_.gravity(), s.t - t);
        t = s.t;
        held = s;
        poses.push_back({t, x.R, x.p});
    }
    return poses;
}

// Deskewed (Sec. "no constant-velocity prior": the filter's own propagation), cropped,
// downsampled points in the IMU frame at t_start, with their noise.
std::vector<BodyPoint> SecantPlusLocalizer::PrepareBody(const LidarFrame& frame) const {
    const std::vector<StampedImuPose> poses = Revolution(frame.t_start);
    const Eigen::Matrix3d R0t = poses.front().R.transpose();
    const Eigen::Vector3d p0 = poses.front().p;
    LidarFrame local = frame;  // lidar frame at t_start
    std::size_t k = 0;
    for (LidarPoint& lp : local.points) {
        const double t = frame.t_start + lp.time_s;
        while (k + 1 < poses.size() && poses[k + 1].t < t) ++k;
        while (k > 0 && poses[k].t > t) --k;
        Eigen::Matrix3d R = poses[k].R;
        Eigen::Vector3d p = poses[k].p;
        if (k + 1 < poses.size() && t > poses[k].t) {
            const double a = std::min(1.0, (t - poses[k].t) / (poses[k + 1].t - poses[k].t));
            const Eigen::Quaterniond q0(poses[k].R), q1(poses[k + 1].R);
            R = q0.slerp(a, q1).toRotationMatrix();
            p = (1.0 - a) * poses[k].p + a * poses[k + 1].p;
        }
        const Eigen::Vector3d b = T_imu_lidar_ * lp.p.cast<double>();  // IMU frame at t
        const Eigen::Vector3d b0 = R0t * (R * b + p - p0);             // IMU frame at t0
        lp.p = (T_imu_lidar_.inverse() * b0).cast<float>();
    }
    std::vector<Eigen::Vector3f> pts = VoxelDownsample(
        CropRange(Positions(local), config_.scan.min_range_m, config_.scan.max_range_m),
        config_.scan.voxel_m);
    std::vector<BodyPoint> out;
    const double stride = std::max(1.0, double(pts.size()) / config_.scan.max_points);
    for (double i = 0; i < double(pts.size()); i += stride) {
        const Eigen::Vector3d l = pts[std::size_t(i)].cast<double>();
        out.push_back({T_imu_lidar_ * l, PointVariance(config_.measurement, l.norm())});
    }
    return out;
}

// T_map_lidar, its covariance and the information's weakest direction, all for the lidar
// pose with a map-frame rotation error: e_L = J dx, J = [I, -R [t_il]x; 0, R].
void SecantPlusLocalizer::Report(const UpdateResult& u, FrameResult* out) const {
    const NominalState& x = eskf_.x();
    Eigen::Isometry3d T_map_imu = Eigen::Isometry3d::Identity();
    T_map_imu.linear() = x.R;
    T_map_imu.translation() = x.p;
    out->T_map_lidar = T_map_imu * T_imu_lidar_;
    Matrix6d J = Matrix6d::Zero();
    J.topLeftCorner<3, 3>().setIdentity();
    J.topRightCorner<3, 3>() = -x.R * Skew(T_imu_lidar_.translation());
    J.bottomRightCorner<3, 3>() = x.R;
    ReportPoseCovariance(J, PoseBlock(eskf_.P()), u.information, config_.map_error, out);
}

std::unique_ptr<Localizer> MakeSecantPlusLocalizer(const SecantPlusLocalizerConfig& config,
                                                   const PriorMap& map, const LocalizerInit& init) {
    return std::make_unique<SecantPlusLocalizer>(config, map, init);
}

}  // namespace spanbench::localizer
