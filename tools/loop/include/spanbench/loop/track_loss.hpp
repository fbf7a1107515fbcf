// Where a method first lost track, and why, from the error and the method's own status and
// covariance (docs/experiments.md, "Where a method loses track").
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

/// One scored frame as the track-loss rule reads it.
struct TrackFrame {
    double t = 0.0;
    double distance_m = 0.0;                          ///< travelled [m]
    Eigen::Vector3d error = Eigen::Vector3d::Zero();  ///< estimate - truth [m]
    Eigen::Vector2d span_dir = Eigen::Vector2d::UnitX();
    worlds::Zone zone;
    bool lost = false;      ///< the method said lost
    bool degraded = false;  ///< a protection level at or above its alert limit
    bool has_covariance = false;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< position, map frame [m²]
};

struct TrackLoss {
    bool lost = false;  ///< the error went beyond an alert limit and stayed beyond it
    int frame = -1;     ///< index among the scored frames
    double t = 0.0, distance_m = 0.0;
    worlds::Zone zone;
    /// The error's largest part hold_s later (or at the last frame): along, lateral, vertical.
    std::string axis;
    /// What the method said at that frame, by the report's rule: ok, degraded or lost.
    std::string status;
    /// |error| over the reported sigma in the error's direction at that frame (< 0: none).
    double sigma_ratio = -1.0;
    /// no fit | along-span degeneracy | along-span slip | lateral drift | vertical drift, then
    /// "(confidently wrong)" when the method said ok with the error beyond 5 sigma.
    std::string cause;
};

/// The first frame from which the error stays beyond an alert limit (horizontal or vertical)
/// for hold_s (or to the end of the flight, if that comes first).
TrackLoss FindTrackLoss(const std::vector<TrackFrame>& frames, double horizontal_alert_m,
                        double vertical_alert_m, double hold_s = 5.0);

/// "S1" / "T2": a zone as the report names it.
std::string ZoneName(const worlds::Zone& zone);

class JsonWriter;
/// report.json's "track_loss": null, or {frame, t, distance_m, zone, axis, status,
/// sigma_ratio, cause}.
void WriteTrackLoss(JsonWriter& j, const TrackLoss& loss);

}  // namespace spanbench::loop
