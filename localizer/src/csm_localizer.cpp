// CSM and IMU-aided CSM localizers: scan-to-scan correlative matching (Olson 2009).
#include "csm_localizer.hpp"

#include <deque>
#include <optional>

#include "degeneracy.hpp"
#include "methods.hpp"

namespace spanbench::localizer {
namespace {

class CsmLocalizer : public Localizer {
  public:
    CsmLocalizer(const CsmLoopConfig& config, const LocalizerInit& init,
                 std::unique_ptr<KeyframeCorrection> keyframes)
        : config_(config),
          init_(init),
          motion_(config.motion, init),
          matcher_(config.csm),
          keyframes_(std::move(keyframes)),
          integrity_(config.integrity, init.t0) {}

    std::string name() const override { return config_.name; }

    FrameResult process(const LidarFrame& frame, const std::vector<ImuSample>& imu) override {
        const Stopwatch watch;
        motion_.AddImu(imu);
        const double t = frame.t_start;
        FrameResult r;
        r.T_map_lidar = first_ ? init_.T_map_lidar0 : Guess(t);
        const std::vector<Eigen::Vector3f> scan = PrepareScan(frame, motion_, config_.scan);
        const bool usable = static_cast<int>(scan.size()) >= config_.scan.min_points;
        if (!usable) {
            r.status = Status::kLost;
            unbounded_ = true;
        } else if (first_) {
            r.status = Status::kOk;  // the start pose is known (Sec. V)
            r.score = 1.0;
        } else if (!matcher_.has_reference()) {
            r.status = Status::kDegraded;
        } else {
            MatchScan(scan, t, r);
        }
        // The velocity follows the CSM track; a key-frame correction moves the pose only (a jump
        // fed into the velocity would drift the estimate until the next key frame).
        const Eigen::Isometry3d T_tracked = r.T_map_lidar;
        const bool corrected =
            keyframes_ && !first_ && usable && keyframes_->Apply(frame, motion_, r);
        // The gyro bias from the fits' yaw: a key frame's (against the map) where there are key
        // frames, else every matched frame's; the start pose is the first fit.
        if (first_ ||
            (keyframes_ ? corrected && keyframes_->measured_yaw() : r.status == Status::kOk)) {
            motion_.ObserveRotation(t, r.T_map_lidar.rotation(), true);
        }
        first_ = false;
        motion_.Correct(t, T_tracked);
        if (corrected) {
            motion_.Jump(r.T_map_lidar);
            refs_.clear();
        }
        if (r.status != Status::kLost) UpdateReference(scan, r.T_map_lidar);
        r.wall_ms = watch.ms();
        return r;
    }

  private:
    // The search centre: yaw and translation predicted; roll/pitch held (csm) or from the IMU
    // attitude (imu_csm).
    Eigen::Isometry3d Guess(double t) const {
        Eigen::Isometry3d T = motion_.Predict(t);
        const Eigen::Matrix3d tilt = config_.imu_aided && motion_.HasAttitude()
                                         ? TiltOf(motion_.Attitude(t))
                                         : TiltOf(motion_.last_pose().rotation());
        T.linear() = Eigen::AngleAxisd(YawOf(T.rotation()), Eigen::Vector3d::UnitZ()) * tilt;
        return T;
    }

    // Matches the scan around r's guess against the reference scans.
    // The status from the match score and the scan's degeneracy against the reference.
    void MatchScan(const std::vector<Eigen::Vector3f>& scan, double t, FrameResult& r) {
        const CsmMatch m = matcher_.Match(scan, r.T_map_lidar);
        r.T_map_lidar = m.T_map_scan;
        r.score = m.normalized_score;
        r.iterations = 1;
        const Degeneracy d = structure_->Evaluate(scan, r.T_map_lidar);
        IntegrityMonitor::Report(d, r);
        r.status = integrity_.Grade(t, m.score > 0 && r.score >= config_.degraded_score, d);
        // A match to its own earlier scans: each frame's covariance adds to the ones before
        // (a random walk from the known start pose), the odometry's growing uncertainty. A
        // frame that pins no covariance breaks the chain: no bound from then on. secant's key
        // frames correct it against the map, which this sum does not model: no bound either.
        Eigen::Matrix<double, 6, 6> step;
        unbounded_ = unbounded_ || keyframes_ || r.status == Status::kLost ||
                     !IntegrityMonitor::Covariance(d, &step);
        if (!unbounded_) {
            accumulated_ += step;
            r.covariance = accumulated_;
            r.has_covariance = true;
        }
    }

    void UpdateReference(const std::vector<Eigen::Vector3f>& scan, const Eigen::Isometry3d& T) {
        std::vector<Eigen::Vector3f> in_map;
        in_map.reserve(scan.size());
        const Eigen::Isometry3f Tf = T.cast<float>();
        for (const auto& p : scan) in_map.push_back(Tf * p);
        refs_.push_back(std::move(in_map));
        while (static_cast<int>(refs_.size()) > config_.reference_scans) refs_.pop_front();
        std::vector<Eigen::Vector3f> all;
        for (const auto& s : refs_) all.insert(all.end(), s.begin(), s.end());
        structure_.emplace(all, config_.integrity);
        matcher_.SetReference(std::move(all));
    }

    CsmLoopConfig config_;
    LocalizerInit init_;
    MotionModel motion_;
    CorrelativeMatcher matcher_;
    std::unique_ptr<KeyframeCorrection> keyframes_;
    IntegrityMonitor integrity_;
    std::optional<StructureInformation> structure_;
    std::deque<std::vector<Eigen::Vector3f>> refs_;
    bool first_ = true;
    Eigen::Matrix<double, 6, 6> accumulated_ = Eigen::Matrix<double, 6, 6>::Zero();
    bool unbounded_ = false;  ///< a frame without a covariance: the odometry states no bound
};

}  // namespace

std::unique_ptr<Localizer> MakeCsmLoop(const CsmLoopConfig& config, const LocalizerInit& init,
                                       std::unique_ptr<KeyframeCorrection> keyframes) {
    return std::make_unique<CsmLocalizer>(config, init, std::move(keyframes));
}

std::unique_ptr<Localizer> MakeCsmLocalizer(const CsmLocalizerConfig& config,
                                            const LocalizerInit& init) {
    return MakeCsmLoop(CsmLoopOf(config, "csm", false), init);
}

std::unique_ptr<Localizer> MakeImuCsmLocalizer(const ImuCsmLocalizerConfig& config,
                                               const LocalizerInit& init) {
    return MakeCsmLoop(CsmLoopOf(config, "imu_csm", true), init);
}

}  // namespace spanbench::localizer
