// Secant-slope feature matching, Sec. IV: a wire seen in one (levelled) scan gives a secant of
// horizontal length d and slope k (Eq. (8)–(9)); bisection along the map curve finds where the
// map wire has that secant (Eq. (10)–(14)), which fixes the position along the wire.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

struct SecantConfig {
    double gate_m = 3.0;                   ///< scan points this close to a map wire belong to it
    double end_margin_m = 10.0;            ///< ...unless this close to the curve's ends (towers)
    double propagation_distance_m = 60.0;  ///< T_distance of Sec. IV-A: largest gap in a line
    double endpoint_radius_m = 2.0;        ///< neighbours of an extreme point averaged, IV-A (5)
    int min_points = 4;                    ///< fewest points of a usable line
    double min_length_m = 30.0;            ///< shortest usable secant (horizontal)
    double error_threshold_rad = 1e-6;     ///< E_T of the bisection on Eq. (11)
    int max_iterations = 64;
    double min_yaw_extent_m = 30.0;  ///< a line this long also corrects the yaw
    /// Per-axis gates in the wires' frame: an axis whose correction is larger is taken as a
    /// failed match and left alone; the others apply. Along the span a pitch error δθ reads as
    /// a·δθ (a = catenary parameter, ≈ 26 m per degree), across and up it does not.
    double max_along_m = 3.0;
    double max_lateral_m = 3.0;
    double max_vertical_m = 3.0;
    double max_yaw_deg = 2.0;  ///< larger yaw corrections: no correction at all
    /// Sub-conductors of a bundle are ≥ 0.3 m apart: points of one line whose offsets from the
    /// map curve lie within this of each other belong to one conductor; each map wire takes the
    /// conductor nearest to it, not the bundle's average.
    double conductor_link_m = 0.12;
};

/// A secant in a wire's vertical plane: end points (y', z) ordered by y', Eq. (8)–(9).
struct Secant {
    Eigen::Vector2d t0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d t1 = Eigen::Vector2d::Zero();
    double k = 0.0;  ///< slope
    double d = 0.0;  ///< horizontal length [m]
};
Secant MakeSecant(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

struct SecantMatch {
    bool ok = false;
    Eigen::Vector2d e0 = Eigen::Vector2d::Zero();  ///< matched secant on the map curve (y', z)
    Eigen::Vector2d e1 = Eigen::Vector2d::Zero();
    double error_rad = 0.0;  ///< Eq. (11) at the end
    int iterations = 0;
    std::string why;  ///< reason when not ok
};

/// Eq. (11): angle between the predicted and the target secant.
double SecantError(double k_predicted, double k_target);

/// Sec. IV-D: bisection for the secant of horizontal length target.d whose slope is target.k;
/// fails when k lies outside [k_AA', k_BB'] (the secants at the curve's two ends).
SecantMatch MatchSecant(const WireModel& wire, const Secant& target, const SecantConfig& config);

/// Sec. IV-A on the points of one wire in its plane coordinates (x', y', z): the line grown by
/// distance propagation, its extreme points, and the end points as centroids of their
/// neighbours. Empty when the line is too short or too sparse.
std::optional<Secant> ExtractSecant(const std::vector<Eigen::Vector3d>& points_plane,
                                    const SecantConfig& config);

/// The correction a scan's wires ask of a predicted pose.
struct SecantCorrection {
    /// At least one axis passed its gate.
    bool ok = false;
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< add to the predicted position
    /// The measured correction (along, lateral, vertical) in the wires' frame, and which axes
    /// passed their gates (only those are in `translation`).
    Eigen::Vector3d wire_frame = Eigen::Vector3d::Zero();
    bool along_ok = false, lateral_ok = false, vertical_ok = false;
    double yaw_rad = 0.0;  ///< rotate the predicted pose by this about the sensor (z axis)
    bool yaw_ok = false;   ///< a line long enough measured the yaw (else yaw_rad is 0)
    int wires_matched = 0;
    double error_rad = 0.0;  ///< largest Eq. (11) error of the matched secants
};

/// Matches the wires in `scan_map` (scan points placed in the map by the predicted pose, with
/// roll and pitch from the IMU) against the map's wires. `sensor_map` is the predicted sensor
/// position (the centre of the yaw correction).
SecantCorrection EstimateSecantCorrection(const PriorMap& map,
                                          const std::vector<Eigen::Vector3d>& scan_map,
                                          const Eigen::Vector3d& sensor_map,
                                          const SecantConfig& config);

}  // namespace spanbench::localizer
