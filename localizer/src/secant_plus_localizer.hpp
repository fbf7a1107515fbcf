// secant_plus: a tightly coupled wire-aided error-state Kalman filter (Sola 2017) — IMU
// propagation with every sample, deskewing with the filter's own propagation, an iterated
// update per scan against every mapped wire and the tower cloud. Internal: MakeLocalizer makes
// it; tests read its state.
#pragma once

#include <deque>
#include <vector>

#include "iterated_update.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {

class SecantPlusLocalizer : public Localizer {
  public:
    SecantPlusLocalizer(const SecantPlusLocalizerConfig& config, const PriorMap& map,
                        const LocalizerInit& init);

    FrameResult process(const LidarFrame& frame, const std::vector<ImuSample>& imu) override;
    std::string name() const override { return "secant_plus"; }

    /// The filter at the last frame's start.
    const Eskf& filter() const { return eskf_; }
    /// The wires' estimated shapes (none when the config has no shape states).
    const ShapeStates& shapes() const { return shapes_; }

  private:
    struct StampedImuPose {
        double t;
        Eigen::Matrix3d R;
        Eigen::Vector3d p;
    };
    void DriftShapes(double t);
    void PropagateTo(double t);
    std::vector<StampedImuPose> Revolution(double t_start) const;
    std::vector<BodyPoint> PrepareBody(const LidarFrame& frame) const;
    void Report(const UpdateResult& u, FrameResult* out) const;

    SecantPlusLocalizerConfig config_;
    MapFeatures features_;
    Eigen::Isometry3d T_imu_lidar_;
    Eskf eskf_;
    ShapeStates shapes_;
    ImuSample held_;  ///< the last reading used; at rest until the first one
    bool has_held_ = false;
    std::deque<ImuSample> buffer_;  ///< samples after the last frame's start
    double last_match_t_;
};

}  // namespace spanbench::localizer
