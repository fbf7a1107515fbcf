// Flight sampler: inspection flights drawn over the patterns a line inspection flies (beside,
// above or below the outer phase, over the axis, hovering at the towers), both sides, offsets
// and 10-60 km/h; each a pure function of (seed, index, pattern) and the world it flies in.
// A drawn path that would pass closer than a pilot's margin to the ground or a tree crown is
// moved away (lateral offset first, then height) until it clears.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "spanbench/sim/flight.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

enum class FlightKind { kBeside, kAbove, kBelow, kOverAxis, kHover };

/// "beside", "above", "below", "over_axis", "hover".
const char* FlightKindName(FlightKind kind);
/// False for an unknown name.
bool ParseFlightKind(const std::string& name, FlightKind* kind);
const std::vector<FlightKind>& AllFlightKinds();

struct FlightClearance {
    double ground_m = 6.0;  ///< least height of the planned path over the terrain
    double tree_m = 5.0;    ///< least distance to any tree crown (horizontal, up to its apex)
};

/// `base` with the drawn pattern, side, offsets, speed and hover (its towers, ramps, faults,
/// start hold and lead-in are kept); name "<kind>-<index>", seed from (seed, index).
FlightConfig SampleFlight(const FlightConfig& base, const worlds::World& world, std::uint64_t seed,
                          int index, FlightKind kind, const FlightClearance& clearance = {});

/// `flight` moved until its planned path clears the ground and the crowns by `clearance`:
/// closer to the line first (beside it, to a lateral offset of 8 m), then higher, 1 m at a
/// time; unchanged when it already clears. Throws std::invalid_argument if 80 steps do not.
FlightConfig ClearFlight(FlightConfig flight, const worlds::World& world,
                         const FlightClearance& clearance = {});

/// The least ground and tree clearance along the planned path of `flight` (every 0.5 s).
FlightClearance MeasureClearance(const FlightConfig& flight, const worlds::World& world);

}  // namespace spanbench::sim
