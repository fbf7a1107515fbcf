// Loading and emitting flight configurations.
#include "spanbench/common/config_reader.hpp"
#include "spanbench/sim/flight.hpp"
#include "yaml_number.hpp"

namespace spanbench::sim {

FlightConfig LoadFlightConfig(config::Reader& r) {
    FlightConfig c;
    r.Optional("name", &c.name);
    std::string pattern = "inspection";
    r.Optional("pattern", &pattern);
    if (pattern == "inspection") {
        c.pattern = FlightPattern::kInspection;
    } else if (pattern == "corridor") {
        c.pattern = FlightPattern::kCorridor;
    } else {
        r.Fail("pattern", "unknown value '" + pattern + "', expected inspection or corridor");
    }
    std::string side = "left";
    r.Optional("side", &side);
    r.Check(side == "left" || side == "right", "side", "left or right");
    c.left_side = side == "left";
    r.Optional("lateral_offset_m", &c.lateral_offset_m);
    if (c.pattern == FlightPattern::kInspection) {
        r.Check(c.lateral_offset_m >= 5.0 && c.lateral_offset_m <= 100.0, "lateral_offset_m",
                "in [5, 100] (hard minimum 5 m from the outer phase)");
    } else {
        r.Check(std::abs(c.lateral_offset_m) <= 100.0, "lateral_offset_m", "within ±100");
    }
    r.Optional("height_offset_m", &c.height_offset_m);
    r.Check(std::abs(c.height_offset_m) <= 50.0, "height_offset_m", "within ±50");
    r.Optional("speed_kmh", &c.speed_kmh);
    r.Check(c.speed_kmh >= 1.0 && c.speed_kmh <= 60.0, "speed_kmh", "in [1, 60]");
    r.Optional("max_accel_mps2", &c.max_accel_mps2);
    r.Check(c.max_accel_mps2 > 0.0 && c.max_accel_mps2 <= 5.0, "max_accel_mps2", "in (0, 5]");
    r.Optional("hover_at_towers_s", &c.hover_at_towers_s);
    r.Check(c.hover_at_towers_s >= 0.0 && c.hover_at_towers_s <= 3600.0, "hover_at_towers_s",
            "in [0, 3600]");
    r.Optional("start_hold_s", &c.start_hold_s);
    r.Check(c.start_hold_s >= 0.0 && c.start_hold_s <= 600.0, "start_hold_s", "in [0, 600]");
    r.Optional("first_tower", &c.first_tower);
    r.Check(c.first_tower >= 0, "first_tower", ">= 0");
    r.Optional("last_tower", &c.last_tower);
    r.Check(c.last_tower == -1 || c.last_tower > c.first_tower, "last_tower",
            "-1 or greater than first_tower");
    r.Optional("lead_m", &c.lead_m);
    // One path sample per metre of lead-in and lead-out.
    r.Check(c.lead_m >= 0.0 && c.lead_m <= 10000.0, "lead_m", "in [0, 10000] (one sample per m)");
    r.Optional("smoothing_m", &c.smoothing_m);
    r.Check(c.smoothing_m >= 0.0 && c.smoothing_m <= 200.0, "smoothing_m", "in [0, 200]");
    r.Optional("duration_s", &c.duration_s);
    r.Check(c.duration_s >= 0.0 && c.duration_s <= 86400.0, "duration_s", "in [0, 86400]");
    r.Optional("tilt_with_acceleration", &c.tilt_with_acceleration);
    r.Optional("seed", &c.seed);
    if (r.Has("faults")) {
        config::Reader f = r.Child("faults");
        c.faults = LoadFaultConfig(f);
    }
    r.Finish();
    return c;
}

FlightConfig LoadFlightConfigFile(const std::string& path) {
    config::Reader r = config::Reader::FromFile(path);
    return LoadFlightConfig(r);
}

YAML::Node FlightConfigToYaml(const FlightConfig& c) {
    YAML::Node n;
    n["name"] = c.name;
    n["pattern"] = c.pattern == FlightPattern::kInspection ? "inspection" : "corridor";
    n["side"] = c.left_side ? "left" : "right";
    n["lateral_offset_m"] = Num(c.lateral_offset_m);
    n["height_offset_m"] = Num(c.height_offset_m);
    n["speed_kmh"] = Num(c.speed_kmh);
    n["max_accel_mps2"] = Num(c.max_accel_mps2);
    n["hover_at_towers_s"] = Num(c.hover_at_towers_s);
    // Written only when set, so flights without a hold keep their recorded bytes.
    if (c.start_hold_s > 0.0) n["start_hold_s"] = Num(c.start_hold_s);
    n["first_tower"] = c.first_tower;
    n["last_tower"] = c.last_tower;
    n["lead_m"] = Num(c.lead_m);
    n["smoothing_m"] = Num(c.smoothing_m);
    n["duration_s"] = Num(c.duration_s);
    n["tilt_with_acceleration"] = c.tilt_with_acceleration;
    n["seed"] = c.seed;
    n["faults"] = FaultConfigToYaml(c.faults);
    return n;
}

}  // namespace spanbench::sim
