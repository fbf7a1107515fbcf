// Where a method first lost track (track_loss.hpp).
#include "spanbench/loop/track_loss.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "spanbench/loop/json.hpp"

namespace spanbench::loop {
namespace {

bool Beyond(const TrackFrame& f, double h, double v) {
    return f.error.head<2>().norm() > h || std::abs(f.error.z()) > v;
}

// The error split along the span, across it and vertically.
Eigen::Vector3d Parts(const TrackFrame& f) {
    const Eigen::Vector2d d = f.span_dir;
    return {std::abs(f.error.head<2>().dot(d)),
            std::abs(f.error.x() * -d.y() + f.error.y() * d.x()), std::abs(f.error.z())};
}

// The reported horizontal covariance is long along the span: its major axis within 30 deg of
// the span and at least twice the minor one (the scan does not pin the span direction).
bool WeakAlongSpan(const TrackFrame& f) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(f.covariance.topLeftCorner<2, 2>());
    const double minor = std::max(es.eigenvalues()(0), 0.0), major = es.eigenvalues()(1);
    const Eigen::Vector2d axis = es.eigenvectors().col(1);
    return major >= 4.0 * minor && std::abs(axis.dot(f.span_dir)) >= std::cos(M_PI / 6.0);
}

}  // namespace

std::string ZoneName(const worlds::Zone& zone) {
    return (zone.kind == worlds::Zone::Kind::kTower ? "T" : "S") + std::to_string(zone.index);
}

TrackLoss FindTrackLoss(const std::vector<TrackFrame>& frames, double horizontal_alert_m,
                        double vertical_alert_m, double hold_s) {
    TrackLoss out;
    const int n = static_cast<int>(frames.size());
    int start = -1;  // the first frame of the current run of frames beyond a limit
    int found = -1, later = -1;
    for (int k = 0; k < n; ++k) {
        if (!Beyond(frames[k], horizontal_alert_m, vertical_alert_m)) {
            start = -1;
            continue;
        }
        if (start < 0) start = k;
        if (frames[k].t - frames[start].t >= hold_s || k == n - 1) {
            found = start, later = k;
            break;
        }
    }
    if (found < 0) return out;
    const TrackFrame& f = frames[found];
    out.lost = true;
    out.frame = found;
    out.t = f.t;
    out.distance_m = f.distance_m;
    out.zone = f.zone;
    const Eigen::Vector3d parts = Parts(frames[later]);
    int axis = 0;
    parts.maxCoeff(&axis);
    out.axis = axis == 0 ? "along" : axis == 1 ? "lateral" : "vertical";
    out.status = f.lost ? "lost" : f.degraded ? "degraded" : "ok";
    if (f.has_covariance && f.error.norm() > 0.0) {
        const Eigen::Vector3d u = f.error.normalized();
        const double var = u.dot(f.covariance * u);
        if (var > 0.0) out.sigma_ratio = f.error.norm() / std::sqrt(var);
    }
    if (f.lost) {
        out.cause = "no fit";
    } else if (axis == 0) {
        out.cause =
            !f.has_covariance || WeakAlongSpan(f) ? "along-span degeneracy" : "along-span slip";
    } else {
        out.cause = axis == 1 ? "lateral drift" : "vertical drift";
    }
    if (!f.lost && !f.degraded && out.sigma_ratio > 5.0) out.cause += " (confidently wrong)";
    return out;
}

void WriteTrackLoss(JsonWriter& j, const TrackLoss& loss) {
    j.Key("track_loss");
    if (!loss.lost) {
        j.Null();
        return;
    }
    j.BeginObject().Key("frame").Integer(loss.frame);
    j.Key("t").Number(loss.t).Key("distance_m").Number(loss.distance_m);
    j.Key("zone").String(ZoneName(loss.zone)).Key("axis").String(loss.axis);
    j.Key("status").String(loss.status);
    if (loss.sigma_ratio >= 0) {
        j.Key("sigma_ratio").Number(loss.sigma_ratio);
    } else {
        j.Key("sigma_ratio").Null();
    }
    j.Key("cause").String(loss.cause).EndObject();
}

}  // namespace spanbench::loop
