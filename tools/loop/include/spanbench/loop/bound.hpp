// The physical limit of a flight: the posterior Cramér–Rao bound of a 15-state error-state
// filter (position, velocity, attitude, accelerometer and gyro bias) run along the TRUE
// trajectory: propagated with the IMU's noise model at every sample, updated at every scan with
// the information its returns would give — each conductor / shield-wire return its 2-D residual
// across the true catenary, each tower return its residual along the true face normal (range
// noise σ), less what a common map error per wire and per tower hides. What no estimator of this
// sensor set-up can beat; reported along the span, lateral and vertical (the secant method's weak
// axis is along: a·δk, DESIGN.md).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

struct BoundOptions {
    double range_noise_sigma_m = 0.03;  ///< per-return noise (the sensor's range noise)
    /// σ of the map's error: one common offset per wire and per tower, which averaging returns
    /// cannot remove (0: a perfect map).
    double map_error_m = 0.0;
    double position_prior_m = 0.01;  ///< the known start pose (Sec. V)
    double velocity_prior_mps = 0.05;
    double attitude_prior_deg = 0.01;
    double accel_bias_prior_mps2 = 0.0;  ///< the simulated biases start at zero
    double gyro_bias_prior_radps = 0.0;
    double tower_normal_search_m = 1.0;  ///< a tower return's face must be this close
    /// Ground returns count too (along the terrain's normal), as for a map that holds the
    /// ground (`content: full`); the terrain shares one common map error.
    bool terrain = false;
    int max_points_per_frame = 4000;  ///< evenly thinned beyond (information is additive)
};

/// σ of the bound at one scan start, in the span's frame at the UAV (as sim::ScoreTrajectory).
struct FrameBound {
    double t = 0.0;
    double along_m = 0.0, lateral_m = 0.0, vertical_m = 0.0;
    worlds::Zone zone;
    int wire_returns = 0, tower_returns = 0;
};

struct BoundSummary {
    /// RMS of σ over the span frames (the zone where the wires are all there is).
    double along_rms_m = 0.0, lateral_rms_m = 0.0, vertical_rms_m = 0.0;
    int span_frames = 0;
};

class BoundRecursion {
  public:
    /// `world` and `flight` must outlive the recursion. The flight's IMU samples drive the
    /// propagation (noise densities from `imu`); its dense trajectory is the truth.
    BoundRecursion(const worlds::World& world, const sim::FlightRecord& flight,
                   const sim::ImuConfig& imu, const BoundOptions& options = {});
    ~BoundRecursion();
    /// Propagates to the frame's start and adds its returns' information.
    void Add(const sim::RecordedFrame& frame);
    const std::vector<FrameBound>& frames() const { return frames_; }
    BoundSummary Summary() const;
    /// The 15×15 covariance now (δp, δv, δθ, δb_a, δb_g; world frame, global angle errors).
    const Eigen::Matrix<double, 15, 15>& covariance() const { return P_; }

  private:
    struct Towers;
    void PropagateTo(double t);
    const worlds::World& world_;
    const sim::FlightRecord& flight_;
    sim::ImuConfig imu_;
    BoundOptions options_;
    std::unique_ptr<Towers> towers_;
    Eigen::Matrix<double, 15, 15> P_;
    double t_ = 0.0;
    std::size_t next_imu_ = 0;
    std::vector<FrameBound> frames_;
};

/// t,along_m,lateral_m,vertical_m,zone,wire_returns,tower_returns per frame.
std::string BoundCsv(const std::vector<FrameBound>& frames);

/// Along-span, lateral and vertical unit vectors at a horizontal position (the span leaving the
/// tower of that zone, as the scoring does; x-axis without towers).
Eigen::Matrix3d SpanAxes(const worlds::World& world, const Eigen::Vector3d& position);

}  // namespace spanbench::loop
