// The flight sampler (flight_sampler.hpp).
#include "spanbench/sim/flight_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spanbench/worlds/random.hpp"

namespace spanbench::sim {
namespace {

constexpr std::uint64_t kFlightStream = 0xf1a9;

double Signed(random::Stream& s, double lo, double hi) {
    return (s.Bernoulli(0.5) ? 1.0 : -1.0) * s.Uniform(lo, hi);
}

// Horizontal clearance from a point to a tree's crown cone (its apex above the crown), or the
// distance to the apex when the point is higher than the tree.
double TreeClearance(const worlds::Tree& tree, const Eigen::Vector3d& p) {
    const double d = (p.head<2>() - tree.ground.head<2>()).norm();
    const double h = p.z() - tree.ground.z();
    if (h >= tree.height_m) return std::hypot(d, h - tree.height_m);
    const double crown = std::max(1e-6, tree.height_m - tree.crown_base_m);
    const double r = h <= tree.crown_base_m ? tree.crown_radius_m
                                            : tree.crown_radius_m * (tree.height_m - h) / crown;
    return d - r;
}

}  // namespace

const char* FlightKindName(FlightKind kind) {
    switch (kind) {
        case FlightKind::kBeside:
            return "beside";
        case FlightKind::kAbove:
            return "above";
        case FlightKind::kBelow:
            return "below";
        case FlightKind::kOverAxis:
            return "over_axis";
        case FlightKind::kHover:
            return "hover";
    }
    return "?";
}

const std::vector<FlightKind>& AllFlightKinds() {
    static const std::vector<FlightKind> kAll = {FlightKind::kBeside, FlightKind::kAbove,
                                                 FlightKind::kBelow, FlightKind::kOverAxis,
                                                 FlightKind::kHover};
    return kAll;
}

bool ParseFlightKind(const std::string& name, FlightKind* kind) {
    for (FlightKind k : AllFlightKinds()) {
        if (name == FlightKindName(k)) {
            *kind = k;
            return true;
        }
    }
    return false;
}

FlightClearance MeasureClearance(const FlightConfig& flight, const worlds::World& world) {
    const FlightTrajectory path(world, flight);
    FlightClearance least{std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity()};
    const double T = path.duration_s();
    for (double t = 0.0;; t = std::min(T, t + 0.5)) {
        const Eigen::Vector3d p = path.At(t).T_world_body.translation();
        least.ground_m = std::min(least.ground_m, p.z() - world.terrain.Height(p.x(), p.y()));
        for (const worlds::Tree& tree : world.trees) {
            if ((p.head<2>() - tree.ground.head<2>()).squaredNorm() > 60.0 * 60.0) continue;
            least.tree_m = std::min(least.tree_m, TreeClearance(tree, p));
        }
        if (t >= T) break;
    }
    return least;
}

FlightConfig SampleFlight(const FlightConfig& base, const worlds::World& world, std::uint64_t seed,
                          int index, FlightKind kind, const FlightClearance& clearance) {
    random::Stream s(random::Key(seed, kFlightStream, static_cast<std::uint64_t>(index),
                                 static_cast<std::uint64_t>(kind)));
    FlightConfig f = base;
    f.name = std::string(FlightKindName(kind)) + "-" + std::to_string(index);
    f.seed = (s.NextU64() >> 33) + 1;
    f.left_side = s.Bernoulli(0.5);
    f.pattern = FlightPattern::kInspection;
    f.hover_at_towers_s = 0.0;
    f.speed_kmh = s.Uniform(10.0, 60.0);
    switch (kind) {
        case FlightKind::kBeside:
            f.lateral_offset_m = s.Uniform(10.0, 30.0);
            f.height_offset_m = Signed(s, 2.0, 5.0);
            break;
        case FlightKind::kAbove:
            f.lateral_offset_m = s.Uniform(8.0, 25.0);
            f.height_offset_m = s.Uniform(4.0, 12.0);
            break;
        case FlightKind::kBelow:
            f.lateral_offset_m = s.Uniform(10.0, 30.0);
            f.height_offset_m = -s.Uniform(4.0, 10.0);
            break;
        case FlightKind::kOverAxis:
            f.pattern = FlightPattern::kCorridor;
            f.lateral_offset_m = 0.0;
            f.height_offset_m = s.Uniform(4.0, 10.0);
            break;
        case FlightKind::kHover:
            f.lateral_offset_m = s.Uniform(10.0, 25.0);
            f.height_offset_m = Signed(s, 2.0, 6.0);
            f.speed_kmh = s.Uniform(10.0, 30.0);
            f.hover_at_towers_s = s.Uniform(5.0, 15.0);
            break;
    }
    return ClearFlight(f, world, clearance);
}

FlightConfig ClearFlight(FlightConfig f, const worlds::World& world,
                         const FlightClearance& clearance) {
    // Closer to the line first (a tree conflict beside it), then higher, 1 m at a time.
    for (int step = 0; step < 80; ++step) {
        const FlightClearance c = MeasureClearance(f, world);
        const bool ground = c.ground_m < clearance.ground_m;
        const bool trees = c.tree_m < clearance.tree_m;
        if (!ground && !trees) return f;
        if (trees && !ground && f.pattern == FlightPattern::kInspection &&
            f.lateral_offset_m > 8.0) {
            f.lateral_offset_m = std::max(8.0, f.lateral_offset_m - 2.0);
        } else if (f.height_offset_m + 1.0 <= 50.0) {  // the flight files' limit
            f.height_offset_m += 1.0;
        } else {
            break;
        }
    }
    throw std::invalid_argument("flight sampler: no clear path for " + f.name + " in world '" +
                                world.recipe.name + "'");
}

}  // namespace spanbench::sim
