// Flights along the corridor (configs/flights/*.yaml): an inspection pass beside the outer phase
// or a corridor pass over the line, smooth in position (C² path, minimum-jerk speed ramps), yaw
// following the line, body tilted with the acceleration, optional hover at towers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/sim/faults.hpp"
#include "spanbench/sim/flight_control.hpp"
#include "spanbench/sim/spline.hpp"
#include "spanbench/sim/trajectory.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::config {
class Reader;
}

namespace spanbench::sim {

enum class FlightPattern {
    kInspection,  ///< beside the outer phase, height relative to that conductor
    kCorridor,    ///< over the line axis, height relative to the highest wire (mapping)
};

struct FlightConfig {
    std::string name = "inspect";
    FlightPattern pattern = FlightPattern::kInspection;
    bool left_side = true;           ///< side of the line (seen from tower 0 towards the last)
    double lateral_offset_m = 15.0;  ///< from the outer phase (inspection) or the axis (corridor)
    double height_offset_m = -5.0;   ///< from the reference conductor / highest wire (+ = above)
    double speed_kmh = 20.0;
    double max_accel_mps2 = 1.0;
    double hover_at_towers_s = 0.0;  ///< stop and hover this long at every inner tower
    /// Hold still at the start point this long before the first ramp: the time a user's
    /// estimator gets for its static IMU alignment (FAST-LIO2's init, coarse alignment).
    double start_hold_s = 0.0;
    int first_tower = 0;
    int last_tower = -1;        ///< -1: the last tower
    double lead_m = 20.0;       ///< straight extension before the first / after the last tower
    double smoothing_m = 40.0;  ///< moving-average window that rounds corners and tower cusps
    double duration_s = 0.0;    ///< 0: the whole path
    /// Tilt the body with the acceleration (thrust axis ∥ ā − g, ā = mean acceleration over
    /// 0.5 s) as a multirotor does; false keeps it level (yaw only).
    bool tilt_with_acceleration = true;
    std::uint64_t seed = 1;
    FaultConfig faults;
};

FlightConfig LoadFlightConfig(config::Reader& reader);
FlightConfig LoadFlightConfigFile(const std::string& path);
YAML::Node FlightConfigToYaml(const FlightConfig& config);

/// Speed profile over path length with minimum-jerk ramps v(τ) = v0 + (v1 − v0)(10u³ − 15u⁴ +
/// 6u⁵), u = τ/T: acceleration and jerk are continuous and zero at the ends of every ramp.
class SpeedProfile {
  public:
    /// Stops (v = 0, with their hover time) at 0, at each of `stops_m`, and at `length_m`;
    /// the first ramp starts after `start_hold_s` at rest at s = 0.
    SpeedProfile(double length_m, double cruise_mps, double max_accel_mps2,
                 const std::vector<double>& stops_m, double hover_s, double start_hold_s = 0.0);
    /// Path position, speed, acceleration and jerk along the path at time t.
    void At(double t, double* s, double* v, double* a, double* j = nullptr) const;
    double duration_s() const;

  private:
    struct Piece {
        double t0, T, s0, v0, v1;
    };
    std::vector<Piece> pieces_;
};

/// The planned path flown exactly (the kinematic model), and the reference of the multirotor.
class FlightTrajectory : public Trajectory, public ReferencePath {
  public:
    /// Throws std::invalid_argument when the world cannot host the flight (tower range outside
    /// the world, a span without wires). The path's height follows `height_policy`.
    FlightTrajectory(const worlds::World& world, const FlightConfig& config,
                     HeightPolicy height_policy = HeightPolicy::kFollowSag);

    BodyState At(double t) const override;
    BodyState Motion(double t) const override;
    double duration_s() const override;
    ReferenceState Reference(double t) const override;
    double path_length_m() const { return x_.back(); }

  private:
    struct Kinematics {
        Eigen::Vector3d p, v, a, j;  ///< position and its first three time derivatives
        double yaw, yaw_rate, yaw_accel;
    };
    Kinematics Evaluate(double t) const;
    /// Tilted body rotation and its body-frame angular velocity (analytic) at t.
    void Attitude(double t, const Kinematics& k, Eigen::Matrix3d* R, Eigen::Vector3d* w) const;

    CubicSpline x_, y_, z_;
    SpeedProfile speed_;
    bool tilt_ = true;
    double duration_ = 0.0;
};

}  // namespace spanbench::sim
