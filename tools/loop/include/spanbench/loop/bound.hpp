// The physical limit of a flight: the posterior Cramér–Rao bound of a 15-state error-state
// filter (position, velocity, attitude, accelerometer and gyro bias) run along the TRUE
// trajectory: propagated with the IMU's noise model at every sample, updated at every scan with
// the information its returns would give — each return of a mapped wire its 2-D residual across
// the true catenary, each return of a mapped tower its residual along the true face normal (range
// noise σ) — against a map whose every element (wire, tower, the ground) is off by its own
// common offset m ~ N(0, σ_e² I). That offset is the same unknown scan after scan: the
// recursion carries it as 3 more states while the element is in view (full augmentation), so
// averaging scans cannot remove it. What no estimator of this sensor set-up and this map can
// beat; reported along the span, lateral and vertical (the secant method's weak axis is along:
// a·δk, DESIGN.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

class TowerFaces;

/// The map a localizer uses, element by element: σ per axis of each element's common offset
/// from the truth [m] (MeasureMapErrors). Wires and towers it does not hold give no information.
struct MapElementErrors {
    std::map<int, double> wires;   ///< index in World::wires -> σ
    std::map<int, double> towers;  ///< tower instance (Mesh::instances) -> σ
};

struct BoundOptions {
    double range_noise_sigma_m = 0.03;  ///< per-return noise (the sensor's range noise)
    /// σ per axis of the map's error of every element `map` does not list — every wire and
    /// tower without `map`, and the ground (0: a perfect map).
    double map_error_m = 0.0;
    /// The map's own wires and towers with their own errors; without it every true wire and
    /// tower counts, each with `map_error_m`.
    std::optional<MapElementErrors> map;
    /// An element's offset is marginalised out once unseen this long [s] (exact if it is not
    /// seen again; seen again, it starts afresh). 0: a new independent offset at every scan,
    /// the bound before the augmentation (a limiting case, for comparison).
    double forget_after_s = 5.0;
    double position_prior_m = 0.01;  ///< the known start pose (Sec. V)
    double velocity_prior_mps = 0.05;
    double attitude_prior_deg = 0.01;
    /// The IMU's turn-on biases (σ per axis): those the flight's conditions draw (0: ideal).
    double accel_bias_prior_mps2 = 0.0;
    double gyro_bias_prior_radps = 0.0;
    double tower_normal_search_m = 1.0;  ///< a tower return's face must be this close
    /// Ground returns count too (along the terrain's normal), as for a map that holds the
    /// ground (`content: full`); the terrain shares one common map error.
    bool terrain = false;
    int max_points_per_frame = 4000;  ///< evenly thinned beyond (information is additive)
    /// Sampled error realisations of the optimal estimator of this linear-Gaussian model (0:
    /// none): how far one flight's rms may fall below the bound by chance.
    int monte_carlo_runs = 0;
    std::uint64_t monte_carlo_seed = 1;
};

/// σ of the bound at one scan start, in the span's frame at the UAV (as sim::ScoreTrajectory).
struct FrameBound {
    double t = 0.0;
    double along_m = 0.0, lateral_m = 0.0, vertical_m = 0.0;
    worlds::Zone zone;
    int wire_returns = 0, tower_returns = 0;  ///< returns of mapped elements, used
    int map_states = 0;                       ///< map elements carried as states after it
};

struct BoundSummary {
    /// RMS of σ over the span frames (the zone where the wires are all there is).
    double along_rms_m = 0.0, lateral_rms_m = 0.0, vertical_rms_m = 0.0;
    int span_frames = 0;
    /// Per Monte Carlo run: the realised along-span rms over the span frames.
    std::vector<double> along_rms_runs_m;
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
    Eigen::Matrix<double, 15, 15> covariance() const { return P_.topLeftCorner<15, 15>(); }
    /// The covariance of a map element's offset (kind 0 wire, 1 tower, 2 ground; its id) while
    /// it is a state; std::nullopt otherwise.
    std::optional<Eigen::Matrix3d> ElementCovariance(int kind, int id) const;

  private:
    struct Element {
        int kind = 0, id = 0;
        double last_seen = 0.0;
    };
    void PropagateTo(double t);
    int StateOf(int kind, int id, double sigma);  ///< adds the element's states if new
    void Forget(double t);
    const worlds::World& world_;
    const sim::FlightRecord& flight_;
    sim::ImuConfig imu_;
    BoundOptions options_;
    std::unique_ptr<TowerFaces> towers_;
    Eigen::MatrixXd P_;              ///< (15 + 3 elements)², the elements' offsets after the 15
    std::vector<Element> elements_;  ///< in state order
    Eigen::MatrixXd E_;              ///< Monte Carlo errors, one column per run
    std::vector<double> run_along_sq_;
    double t_ = 0.0;
    std::size_t next_imu_ = 0;
    std::vector<FrameBound> frames_;
};

/// t,along_m,lateral_m,vertical_m,zone,wire_returns,tower_returns,map_states per frame.
std::string BoundCsv(const std::vector<FrameBound>& frames);

/// Along-span, lateral and vertical unit vectors at a horizontal position (the span leaving the
/// tower of that zone, as the scoring does; x-axis without towers).
Eigen::Matrix3d SpanAxes(const worlds::World& world, const Eigen::Vector3d& position);

/// Each mapped wire's and tower's own error against the truth (bound_map.cpp): a wire the rms
/// distance of its curve from the true catenary it matches, over the fitted range, as σ per axis
/// across the wire (rms / √2); a tower the least-squares common offset of its map points from
/// the true faces (|offset| / √3). Unmatched elements are left out.
MapElementErrors MeasureMapErrors(const localizer::PriorMap& map, const worlds::World& world,
                                  double tower_normal_search_m = 1.0);

}  // namespace spanbench::loop
