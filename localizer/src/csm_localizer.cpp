// CSM and IMU-aided CSM localizers: scan-to-scan correlative matching (Olson 2009).
#include "csm_localizer.hpp"

namespace spanbench::localizer {
namespace {

class CsmLocalizer : public Localizer {
  public:
    CsmLocalizer(const CsmLocalizerConfig& config, const LocalizerInit& init, const PriorMap* map)
        : config_(config),
          init_(init),
          map_(map),
          motion_(config.motion, init),
          matcher_(config.csm),
          last_keyframe_(init.T_map_lidar0.translation()) {}

    std::string name() const override {
        return config_.secant ? "secant" : config_.imu_aided ? "imu_csm" : "csm";
    }

    FrameResult process(const LidarFrame& frame, const std::vector<ImuSample>& imu) override {
        const Stopwatch watch;
        motion_.AddImu(imu);
        const double t = frame.t_start;
        FrameResult r;
        r.T_map_lidar = first_ ? init_.T_map_lidar0 : Guess(t);
        const std::vector<Eigen::Vector3f> scan = PrepareScan(frame, motion_, config_.scan);
        if (static_cast<int>(scan.size()) < config_.scan.min_points) {
            r.status = Status::kLost;
        } else if (first_) {
            r.status = Status::kOk;  // the start pose is known (Sec. V)
            r.score = 1.0;
        } else if (!matcher_.has_reference()) {
            r.status = Status::kDegraded;
        } else {
            const CsmMatch m = matcher_.Match(scan, r.T_map_lidar);
            r.T_map_lidar = m.T_map_scan;
            r.score = m.normalized_score;
            r.iterations = 1;
            r.status =
                m.score > 0 && r.score >= config_.degraded_score ? Status::kOk : Status::kDegraded;
        }
        if (config_.secant && !first_ && r.status != Status::kLost) ApplyKeyframe(frame, r);
        first_ = false;
        motion_.Correct(t, r.T_map_lidar);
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

    // Sec. V: once keyframe_distance_m has been travelled since the last correction, the wires'
    // secants in this scan correct the CSM pose (Sec. IV), and scan-to-scan matching restarts
    // from the corrected pose. Frames without a usable wire wait for the next one.
    void ApplyKeyframe(const LidarFrame& frame, FrameResult& r) {
        if ((r.T_map_lidar.translation() - last_keyframe_).norm() < config_.keyframe_distance_m) {
            return;
        }
        std::vector<Eigen::Vector3d> in_map;
        for (const auto& p : PrepareScan(frame, motion_, config_.secant_scan)) {
            in_map.push_back(r.T_map_lidar * p.cast<double>());
        }
        const SecantCorrection c = EstimateSecantCorrection(
            *map_, in_map, r.T_map_lidar.translation(), config_.secant_config);
        if (!c.ok) return;
        r.T_map_lidar.linear() =
            Eigen::AngleAxisd(c.yaw_rad, Eigen::Vector3d::UnitZ()) * r.T_map_lidar.linear();
        r.T_map_lidar.translation() += c.translation;
        r.iterations += 1;
        last_keyframe_ = r.T_map_lidar.translation();
        refs_.clear();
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
        matcher_.SetReference(all);
    }

    CsmLocalizerConfig config_;
    LocalizerInit init_;
    const PriorMap* map_;
    MotionModel motion_;
    CorrelativeMatcher matcher_;
    std::deque<std::vector<Eigen::Vector3f>> refs_;
    bool first_ = true;
    Eigen::Vector3d last_keyframe_;
};

}  // namespace

CsmLocalizerConfig LoadCsmLocalizerConfig(config::Reader& r, bool imu_aided) {
    CsmLocalizerConfig c;
    c.imu_aided = imu_aided;
    c.motion.use_imu = imu_aided;
    // imu_csm trusts the gyro's yaw: a narrow yaw window, no yaw in the refinement (scan-to-scan
    // refinement on VLP-16 rings is biased towards zero motion). The IMU prediction (gyro
    // attitude, accelerometer-integrated velocity) is a motion prior on the lattice search, and
    // sparse wire samples are drawn out along their lines; the sub-cell refinement, which pulls
    // the sparse samples back onto the previous scan's, is off.
    CsmConfig csm_defaults;
    if (imu_aided) {
        csm_defaults.window_yaw_deg = 1.0, csm_defaults.refine_yaw = false;
        csm_defaults.refine = false;
        csm_defaults.refine_structure_radius_m = 6.0;
        csm_defaults.prior_weight_per_m2 = 1.0;
        csm_defaults.prior_weight_per_deg2 = 1.0;
    }
    config::Reader csm = r.Child("csm");
    c.csm = LoadCsmConfig(csm, csm_defaults);
    config::Reader motion = r.Child("motion");
    c.motion.use_imu = imu_aided;
    {
        MotionConfig defaults = c.motion;
        c.motion = LoadMotionConfig(motion);
        if (!motion.Has("use_imu")) c.motion.use_imu = defaults.use_imu;
        if (!motion.Has("accel_velocity")) c.motion.accel_velocity = imu_aided;
        // 250 s at 200 Hz: longer than any acceleration phase, which tilts the apparent vertical.
        if (imu_aided && !motion.Has("tilt_gain")) c.motion.tilt_gain = 0.00002;
    }
    ScanConfig scan_defaults;
    scan_defaults.voxel_m = c.csm.resolution_m;
    config::Reader scan = r.Child("scan");
    c.scan = LoadScanConfig(scan, scan_defaults);
    r.Optional("reference_scans", &c.reference_scans);
    r.Check(c.reference_scans >= 1 && c.reference_scans <= 20, "reference_scans", "in [1, 20]");
    r.Optional("degraded_score", &c.degraded_score);
    r.Check(c.degraded_score >= 0.0 && c.degraded_score <= 1.0, "degraded_score", "in [0, 1]");
    r.Finish();
    return c;
}

CsmLocalizerConfig LoadSecantLocalizerConfig(config::Reader& r) {
    config::Reader secant = r.Child("secant");
    const SecantConfig secant_config = LoadSecantConfig(secant);
    double keyframe_distance_m = 10.0;
    r.Optional("keyframe_distance_m", &keyframe_distance_m);
    r.Check(keyframe_distance_m >= 0.0, "keyframe_distance_m", ">= 0");
    ScanConfig scan_defaults;
    scan_defaults.max_range_m = 100.0;
    scan_defaults.voxel_m = 0.0;
    scan_defaults.max_points = 60000;
    scan_defaults.min_points = 1;
    config::Reader scan = r.Child("secant_scan");
    const ScanConfig secant_scan = LoadScanConfig(scan, scan_defaults);
    CsmLocalizerConfig c = LoadCsmLocalizerConfig(r, true);  // the rest: imu_csm's keys
    c.secant = true;
    c.secant_config = secant_config;
    c.keyframe_distance_m = keyframe_distance_m;
    c.secant_scan = secant_scan;
    return c;
}

std::unique_ptr<Localizer> MakeCsmLocalizer(const CsmLocalizerConfig& config,
                                            const LocalizerInit& init, const PriorMap* map) {
    if (config.secant && !map) throw std::invalid_argument("secant needs a prior map");
    return std::make_unique<CsmLocalizer>(config, init, map);
}

}  // namespace spanbench::localizer
