// The scan-to-map localizer loop shared by NDT and GICP: predict, deskew, align, grade.
#include "scan_to_map.hpp"

namespace spanbench::localizer {
namespace {

class ScanToMapLocalizer : public Localizer {
  public:
    ScanToMapLocalizer(const ScanToMapConfig& config, const PriorMap& map,
                       const LocalizerInit& init)
        : config_(config), init_(init), motion_(config.motion, init) {
        const auto cloud = VoxelDownsample(map.Cloud(config.wire_spacing_m), config.map_voxel_m);
        if (!cloud.empty()) {
            aligner_ = config.method == "gicp" ? MakeGicpAligner(config, cloud)
                                               : MakeNdtAligner(config, cloud);
        }
    }

    std::string name() const override { return config_.method; }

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
            const bool good = a.converged && a.inlier_ratio >= config_.degraded_inlier_ratio;
            if (a.converged) r.T_map_lidar = a.T_map_scan;
            r.status = good ? Status::kOk : Status::kDegraded;
        }
        first_ = false;
        motion_.Correct(t, r.T_map_lidar);
        r.wall_ms = watch.ms();
        return r;
    }

  private:
    ScanToMapConfig config_;
    LocalizerInit init_;
    MotionModel motion_;
    std::unique_ptr<Aligner> aligner_;
    bool first_ = true;
};

}  // namespace

ScanToMapConfig LoadScanToMapConfig(config::Reader& r, const std::string& method) {
    ScanToMapConfig c;
    c.method = method;
    if (method == "ndt") {
        config::Reader n = r.Child("ndt");
        n.Optional("resolution_m", &c.ndt.resolution_m);
        n.Check(c.ndt.resolution_m > 0.05, "resolution_m", "> 0.05");
        n.Optional("step_size_m", &c.ndt.step_size_m);
        n.Check(c.ndt.step_size_m > 0.0, "step_size_m", "> 0");
        n.Optional("epsilon", &c.ndt.epsilon);
        n.Check(c.ndt.epsilon > 0.0, "epsilon", "> 0");
        n.Optional("max_iterations", &c.ndt.max_iterations);
        n.Check(c.ndt.max_iterations >= 1, "max_iterations", ">= 1");
        n.Finish();
    } else {
        config::Reader g = r.Child("gicp");
        g.Optional("max_correspondence_m", &c.gicp.max_correspondence_m);
        g.Check(c.gicp.max_correspondence_m > 0.0, "max_correspondence_m", "> 0");
        g.Optional("k_correspondences", &c.gicp.k_correspondences);
        g.Check(c.gicp.k_correspondences >= 5, "k_correspondences", ">= 5");
        g.Optional("epsilon", &c.gicp.epsilon);
        g.Check(c.gicp.epsilon > 0.0, "epsilon", "> 0");
        g.Optional("max_iterations", &c.gicp.max_iterations);
        g.Check(c.gicp.max_iterations >= 1, "max_iterations", ">= 1");
        g.Finish();
    }
    config::Reader motion = r.Child("motion");
    c.motion = LoadMotionConfig(motion);
    ScanConfig scan_defaults;
    scan_defaults.voxel_m = 0.5;
    config::Reader scan = r.Child("scan");
    c.scan = LoadScanConfig(scan, scan_defaults);
    r.Optional("map_voxel_m", &c.map_voxel_m);
    r.Check(c.map_voxel_m >= 0.0, "map_voxel_m", ">= 0");
    r.Optional("wire_spacing_m", &c.wire_spacing_m);
    r.Check(c.wire_spacing_m > 0.01, "wire_spacing_m", "> 0.01");
    r.Optional("inlier_distance_m", &c.inlier_distance_m);
    r.Check(c.inlier_distance_m > 0.0, "inlier_distance_m", "> 0");
    r.Optional("degraded_inlier_ratio", &c.degraded_inlier_ratio);
    r.Check(c.degraded_inlier_ratio >= 0.0 && c.degraded_inlier_ratio <= 1.0,
            "degraded_inlier_ratio", "in [0, 1]");
    r.Finish();
    return c;
}

std::unique_ptr<Localizer> MakeScanToMapLocalizer(const ScanToMapConfig& config,
                                                  const PriorMap& map, const LocalizerInit& init) {
    return std::make_unique<ScanToMapLocalizer>(config, map, init);
}

}  // namespace spanbench::localizer
