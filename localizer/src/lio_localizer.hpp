// lio: a FAST-LIO2-style tightly coupled LiDAR-inertial odometry on the prior map (Xu et al.
// 2022). The error-state filter of eskf.hpp is propagated with every IMU sample to each
// sweep's end, the sweep is deskewed by back-propagation, and an iterated update registers its
// downsampled points to planes of the prior map's cloud. Internal: MakeLocalizer makes it;
// tests read its state.
#pragma once

#include <deque>
#include <vector>

#include "lio_deskew.hpp"
#include "lio_update.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {

class LioLocalizer : public Localizer {
  public:
    LioLocalizer(const LioLocalizerConfig& config, const PriorMap& map, const LocalizerInit& init);

    FrameResult process(const LidarFrame& frame, const std::vector<ImuSample>& imu) override;
    std::string name() const override { return "lio"; }

    /// The filter at the last sweep's end.
    const Eskf& filter() const { return eskf_; }
    const LioMap& map() const { return map_; }
    /// True when the last frame was taken in the start hold (zero velocity and rate applied).
    bool held() const { return held_frame_; }

  private:
    void PropagateTo(double t);
    /// Propagates from the filter's time to t_end, keeping the sweep's poses.
    SweepDeskew PropagateSweep(double t_end);
    /// Zero velocity and zero rate while the IMU says the platform is held still.
    void HoldUpdates(double t_end, const std::vector<ImuSample>& imu);
    std::vector<LioPoint> Prepare(const LidarFrame& frame, const SweepDeskew& sweep) const;
    void Report(const NominalState& start_prior, const NominalState& end_prior,
                const LioUpdateResult& u, FrameResult* out) const;

    LioLocalizerConfig config_;
    LioMap map_;
    Eigen::Isometry3d T_imu_lidar_;
    Eskf eskf_;
    ImuSample held_;  ///< the last reading used; at rest until the first one
    bool has_held_ = false;
    std::deque<ImuSample> buffer_;  ///< samples not yet propagated
    MotionModel hold_;              ///< finds the start hold in the IMU data
    bool held_frame_ = false;
    double last_match_t_;
};

}  // namespace spanbench::localizer
