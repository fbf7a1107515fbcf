// The scan-to-map localizer loop shared by NDT and GICP: predict, deskew, align, grade.
#include "scan_to_map.hpp"

#include <functional>
#include <optional>
#include <string>

#include "degeneracy.hpp"
#include "methods.hpp"

namespace spanbench::localizer {
namespace {

using AlignerFactory =
    std::function<std::unique_ptr<Aligner>(const std::vector<Eigen::Vector3f>& map_cloud)>;

class ScanToMapLocalizer : public Localizer {
  public:
    ScanToMapLocalizer(const ScanToMapLocalizerConfig& config, std::string name,
                       const AlignerFactory& make_aligner, const PriorMap& map,
                       const LocalizerInit& init)
        : config_(config),
          name_(std::move(name)),
          init_(init),
          motion_(config.motion, init),
          integrity_(config.integrity, init.t0) {
        const auto cloud = VoxelDownsample(map.Cloud(config.wire_spacing_m), config.map_voxel_m);
        if (!cloud.empty()) {
            aligner_ = make_aligner(cloud);
            structure_.emplace(cloud, config.integrity);
        }
    }

    std::string name() const override { return name_; }

    FrameResult process(const LidarFrame& frame, const std::vector<ImuSample>& imu) override {
        const Stopwatch watch;
        motion_.AddImu(imu);
        const double t = frame.t_start;
        FrameResult r;
        r.T_map_lidar = first_ ? init_.T_map_lidar0 : motion_.Predict(t);
        const std::vector<Eigen::Vector3f> scan = PrepareScan(frame, motion_, config_.scan);
        if (static_cast<int>(scan.size()) < config_.scan.min_points || !aligner_) {
            r.status = Status::kLost;
        } else {
            const AlignResult a = aligner_->Align(scan, r.T_map_lidar);
            r.iterations = a.iterations;
            r.score = a.inlier_ratio;
            const bool fitted = a.converged && a.inlier_ratio >= config_.degraded_inlier_ratio;
            if (a.converged) r.T_map_lidar = a.T_map_scan;
            // Fitness (inlier ratio) and degeneracy (the scan's information against the map).
            const Degeneracy d = structure_->Evaluate(scan, r.T_map_lidar);
            IntegrityMonitor::Report(d, r);
            r.status = integrity_.Grade(t, fitted, d);
            // A registration to the map: its covariance is absolute, the map's error on top.
            if (r.status != Status::kLost && IntegrityMonitor::Covariance(d, &r.covariance)) {
                r.has_covariance = true;
                AddMapError(config_.map_error, &r.covariance);
            }
        }
        // The gyro bias from the map fit's rotation (all three axes); the start pose first.
        if (first_ || r.status == Status::kOk) {
            motion_.ObserveRotation(t, r.T_map_lidar.rotation(), false);
        }
        first_ = false;
        motion_.Correct(t, r.T_map_lidar);
        r.wall_ms = watch.ms();
        return r;
    }

  private:
    ScanToMapLocalizerConfig config_;
    std::string name_;
    LocalizerInit init_;
    MotionModel motion_;
    std::unique_ptr<Aligner> aligner_;
    IntegrityMonitor integrity_;
    std::optional<StructureInformation> structure_;
    bool first_ = true;
};

}  // namespace

std::unique_ptr<Localizer> MakeNdtLocalizer(const NdtLocalizerConfig& config, const PriorMap& map,
                                            const LocalizerInit& init) {
    const auto make = [&config](const auto& cloud) { return MakeNdtAligner(config, cloud); };
    return std::make_unique<ScanToMapLocalizer>(config, "ndt", make, map, init);
}

std::unique_ptr<Localizer> MakeGicpLocalizer(const GicpLocalizerConfig& config, const PriorMap& map,
                                             const LocalizerInit& init) {
    const auto make = [&config](const auto& cloud) { return MakeGicpAligner(config, cloud); };
    return std::make_unique<ScanToMapLocalizer>(config, "gicp", make, map, init);
}

}  // namespace spanbench::localizer
