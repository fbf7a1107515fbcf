// Is a fitted wire a conductor? It must hang from tower to tower with a plausible sag (Sec. III:
// the map stores conductors between towers; fragments of residue or of half-seen wires are not).
#include <algorithm>
#include <cmath>

#include "map_builder_steps.hpp"

namespace spanbench::localizer {
namespace {

// A box in the wire's vertical plane (Eq. (2)): its footprint's extent in x' and y'.
struct PlaneBox {
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
};

PlaneBox InPlane(const TowerBox& b, double yaw) {
    PlaneBox out;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d corner(k & 1 ? b.max.x() : b.min.x(), k & 2 ? b.max.y() : b.min.y());
        const Eigen::Vector2d r = RotateToWirePlane(yaw, corner);
        out.x_lo = std::min(out.x_lo, r.x()), out.x_hi = std::max(out.x_hi, r.x());
        out.y_lo = std::min(out.y_lo, r.y()), out.y_hi = std::max(out.y_hi, r.y());
    }
    return out;
}

}  // namespace

std::pair<int, int> SpannedTowers(const WireModel& w, const std::vector<TowerBox>& boxes,
                                  const MapBuildConfig& c) {
    const double yaw = w.yaw(), lateral = w.Lateral();
    const double y0 = w.curve_a.x(), y1 = w.curve_b.x();
    int ia = -1, ib = -1;
    double ya = -1e300, yb = 1e300;  // the nearest tower beyond each end, along y'
    for (int i = 0; i < int(boxes.size()); ++i) {
        const PlaneBox p = InPlane(boxes[i], yaw);
        // In line with the wire (cross-arms reach out from the body) ...
        if (lateral < p.x_lo - c.tower_reach_m || lateral > p.x_hi + c.tower_reach_m) continue;
        const double y = 0.5 * (p.y_lo + p.y_hi);
        // ... and rising above the wire's end on its side (trees stay below the conductors).
        if (y < 0.5 * (y0 + y1) && boxes[i].max.z() >= w.curve_a.y() && y > ya &&
            p.y_lo <= y0 + c.tower_reach_m) {
            ia = i, ya = y;
        }
        if (y > 0.5 * (y0 + y1) && boxes[i].max.z() >= w.curve_b.y() && y < yb &&
            p.y_hi >= y1 - c.tower_reach_m) {
            ib = i, yb = y;
        }
    }
    // A conductor hangs from a tower. When the far tower is outside the mapped data, the span
    // is at least the stretch from the near tower to the wire's far end.
    if (ia < 0 && ib < 0) return {-1, -1};
    if (ia < 0) ya = y0;
    if (ib < 0) yb = y1;
    const double span = std::max(yb - ya, 1.0), length = y1 - y0;
    if (length < c.min_span_fraction * span) return {-1, -1};
    // z = sum alpha_k u^k, u = (2 y' - y0 - y1) / L: z''(mid) = 8 alpha_2 / L^2 = 1 / a.
    const double alpha2 = w.coefficients.size() > 2 ? w.coefficients[2] : 0.0;
    if (!(alpha2 > 0.0)) return {-1, -1};
    const double a = length * length / (8.0 * alpha2);
    // The tension a strung wire can have bounds a, whatever the span (its sag L^2 / (8 a) grows
    // with the square of the span): a short fit may curve too little to bound it above.
    if (a < c.min_catenary_m) return {-1, -1};
    if (ia >= 0 && ib >= 0 && a > c.max_catenary_m) return {-1, -1};
    return {ia, ib};
}

}  // namespace spanbench::localizer
