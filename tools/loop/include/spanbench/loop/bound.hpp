// An approximate lower bound on a flight's localisation error (how far it holds: docs/design.md,
// "The bound is approximate"): the posterior Cramér–Rao bound of a 15-state error-state filter
// (position, velocity, attitude, accelerometer and gyro bias) run along the TRUE trajectory:
// propagated with the IMU's noise model at every sample, updated at every scan with the information
// its returns would give under the simulator's own measurement model (bound_noise.hpp: range noise
// σ_r·f along the beam, the footprint across it) — each return of a mapped wire its 2-D residual
// across the true catenary, each return of a mapped tower face, tree face or ground its residual
// along the true normal — against a map whose every element (wire, tower, tree, ground tile) is off
// by its own common offset m ~ N(0, σ_e² I), σ_e as measured from the map against the truth. That
// offset is the same unknown scan after scan: the recursion carries it as 3 more states while the
// element is in view (full augmentation), so averaging scans cannot remove it. Reported along the
// span, lateral and vertical (the secant method's weak axis is along: a·δk, docs/design.md). What
// it leaves out (the IMU's scale, misalignment and mounting errors, the clock offset, the
// conductors' sway) it does not count against an estimator: with them the true limit would be
// higher.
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
#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/sim/return_effects.hpp"
#include "spanbench/sim/returns.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

class TowerFaces;

/// The map a localizer uses, element by element: σ per axis of each element's common offset
/// from the truth [m] (MeasureMapErrors). Wires and towers it does not hold give no information.
struct MapElementErrors {
    std::map<int, double> wires;   ///< index in World::wires -> σ
    std::map<int, double> towers;  ///< tower instance (Mesh::instances) -> σ
    std::map<int, double> trees;   ///< tree instance -> σ (`full` maps)
    std::map<int, double> ground;  ///< ground tile (GroundTile) -> σ (`full` maps)
};

/// The ground is mapped and carried tile by tile, kGroundTileM square: each tile's map error is
/// its own (the mapping poses' noise differs along the corridor).
constexpr double kGroundTileM = 25.0;
int GroundTile(const Eigen::Vector3d& w);

struct BoundOptions {
    double range_noise_sigma_m = 0.03;  ///< per-return noise (the sensor's range noise)
    /// The simulator's measurement model (bound_noise.hpp): noise along the beam, the footprint
    /// across it, the SNR factor. false: σ on every residual direction (the earlier model, a
    /// limiting case for comparison).
    bool beam_model = true;
    std::vector<sim::SubRay> footprint = {sim::SubRay{}};  ///< BeamFootprint of the sensor
    sim::ReturnEffectsConfig returns;  ///< the SNR model and the crowns' extinction
    double energy_reference_range_m = 100.0;
    double min_return_energy = 0.0;  ///< the detection threshold (0: every crossing detected)
    /// σ per axis of the map's error of every element without `map`, and of the ground when
    /// `map` measures no ground tile (0: a perfect map). With `map`, an element (a ground tile)
    /// it does not list gives nothing.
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
    /// Ground and tree returns count too (along the true normal), as for a map that holds them
    /// (`content: full`); each ground tile and tree with its own map error (`map`).
    bool terrain = false;
    bool trees = false;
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
    /// Over the span frames from `t_from` on (the frames the score counts).
    BoundSummary Summary(double t_from = -1e300) const;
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
    std::unique_ptr<TowerFaces> towers_, trees_;
    Eigen::MatrixXd P_;              ///< (15 + 3 elements)², the elements' offsets after the 15
    std::vector<Element> elements_;  ///< in state order
    Eigen::MatrixXd E_;              ///< Monte Carlo errors, one column per run
    std::vector<std::vector<double>> run_along_sq_;  ///< per frame, per run
    double t_ = 0.0;
    std::size_t next_imu_ = 0;
    std::vector<FrameBound> frames_;
};

/// t,along_m,lateral_m,vertical_m,zone,wire_returns,tower_returns,map_states per frame.
std::string BoundCsv(const std::vector<FrameBound>& frames);

/// Along-span, lateral and vertical unit vectors at a horizontal position (the span leaving the
/// tower of that zone, as the scoring does; x-axis without towers).
Eigen::Matrix3d SpanAxes(const worlds::World& world, const Eigen::Vector3d& position);

/// The sensor's side of the options: range noise, footprint, SNR model and crowns.
void SetSensor(BoundOptions* o, const sim::LidarConfig& lidar,
               const sim::ReturnEffectsConfig& returns);

/// Each mapped element's own error against the truth (map_truth.cpp): a wire the rms distance
/// of its curve from the true catenary it matches, over the fitted range, as σ per axis across
/// the wire (rms / √2); a tower or tree the least-squares common offset of its map points from
/// the true faces (|offset| / √3); a ground tile the rms height of its map points above the
/// true terrain (`full` maps). Unmatched elements are left out.
MapElementErrors MeasureMapErrors(const localizer::PriorMap& map, const worlds::World& world,
                                  double tower_normal_search_m = 1.0);

}  // namespace spanbench::loop
