// spanbench map --world DIR --out DIR [--record]   (flies its own mapping flight in memory)
// spanbench map --flight DIR --out DIR            (from a recorded mapping flight)
// A thin shell over loop::BuildMap: aggregation with map noise, Sec. III, scores vs the world.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "output_claim.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {

int RunMap(int argc, char** argv) {
    const Args args(
        argc, argv,
        {"world", "flight", "out", "config", "map-noise", "map-noise-m", "map-noise-deg", "seed",
         "frames", "threads", "mapping-flight", "sensor", "imu", "content", "conditions"},
        {"record", "force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench map (--world DIR | --flight DIR) --out DIR\n"
               "         [--config configs/localizer/map.yaml] [--map-noise survey|iid]\n"
               "         [--map-noise-m 0.02] [--map-noise-deg 0.05] [--seed N] [--frames N]\n"
               "         [--threads N]\n"
               "         [--mapping-flight configs/flights/mapping.yaml] [--sensor ..] [--imu ..]\n"
               "         [--content paper|full] [--conditions YAML] [--record] [--force]\n"
               "--world flies a mapping flight in memory (--record also writes it to\n"
               "OUT/mapping_flight); --flight uses a recorded one. Writes OUT/map.yaml,\n"
               "OUT/towers.pcd (the non-wire cloud), on full maps OUT/wires.pcd (the raw wire\n"
               "points) and OUT/map_stats.json. --content (default: the config's) paper keeps\n"
               "tower points + fitted wires, full also ground, trees, residue, raw wire points.\n"
               "--conditions: the mapping flight flies the file's mapping: weather and its\n"
               "IMU/clock errors (default: configs/conditions/default.yaml, realistic).\n"
               "--map-noise: the mapping poses' error, survey (default: a PPK GNSS/INS\n"
               "trajectory's correlated error, fixed boresight and lever arm, plus the per-frame\n"
               "--map-noise-m/-deg) or iid (per-frame noise only).\n"
            << kForceHelp;
        return 0;
    }
    if (args.Has("world") == args.Has("flight")) throw UsageError("give one of --world, --flight");
    const std::string out = args.Require("out");
    RefuseOutputOverInputs(args, "out", {"world", "flight", "config"});
    ClaimOutput(args, "out", kMapOutput);
    const ThreadLimit threads(args);
    loop::MapOptions o;
    config::Reader r = config::Reader::FromFile(args.Get("config", "configs/localizer/map.yaml"));
    o.build = localizer::LoadMapBuildConfig(r);
    if (args.Has("content") &&
        !localizer::ParseMapContent(args.Get("content", ""), &o.build.content)) {
        throw UsageError("--content must be paper or full");
    }
    if (!loop::ParseMapNoiseModel(args.Get("map-noise", "survey"), &o.noise.model)) {
        throw UsageError("--map-noise must be survey or iid");
    }
    o.noise.frame_sigma_m = args.GetDouble("map-noise-m", o.noise.frame_sigma_m, 0.0, 10.0);
    o.noise.frame_sigma_deg = args.GetDouble("map-noise-deg", o.noise.frame_sigma_deg, 0.0, 10.0);
    o.seed = args.GetSeed("seed", 1);
    o.max_frames = args.GetInt("frames", -1, 1);
    o.progress = ProgressBar("aggregate");

    loop::MapResult map;
    io::StagedDir stage(out, "map.yaml");  // renamed into place when complete
    if (args.Has("world")) {
        const std::string world_dir = args.Get("world", "");
        const worlds::World world = worlds::LoadWorld(world_dir);
        sim::FlightSetup setup;
        setup.world_dir = world_dir;
        setup.flight =
            sim::LoadFlightConfigFile(args.Get("mapping-flight", "configs/flights/mapping.yaml"));
        setup.lidar = sim::LoadLidarConfigFile(args.Get("sensor", "configs/sensors/vlp16.yaml"));
        setup.imu = sim::LoadImuConfigFile(args.Get("imu", "configs/imus/adis16448.yaml"));
        setup.max_frames = o.max_frames;
        setup.conditions =
            sim::LoadConditionsFile(args.Get("conditions", "configs/conditions/default.yaml"))
                .Mapping();
        sim::SimulatedFlight flight(world, setup);
        if (args.Has("record")) {
            sim::RecordingTee tee(flight, stage.path() + "/mapping_flight");
            map = loop::BuildMap(tee, &flight.world(), o);
            tee.Finish(world, threads.threads());
        } else {
            map = loop::BuildMap(flight, &flight.world(), o);
        }
    } else {
        if (args.Has("record")) throw UsageError("--record needs --world");
        const auto flight = OpenRecordedFlight(args.Get("flight", ""));
        std::unique_ptr<worlds::World> world;
        if (std::filesystem::exists(flight->world_dir() + "/world.yaml")) {
            world = std::make_unique<worlds::World>(worlds::LoadWorld(flight->world_dir()));
        }
        map = loop::BuildMap(*flight, world.get(), o);
    }
    // A map without a wire localizes nothing along the spans: not an output (a mapping flight
    // too short or beside the corridor).
    if (map.map.wires.empty()) {
        throw UsageError("the map holds no wire (" + std::to_string(map.stats.frames) +
                         " frames aggregated" +
                         (args.Has("frames") ? ", --frames " + args.Get("frames", "") : "") +
                         "): map more of the corridor");
    }
    loop::SaveMapResult(map, stage.path());
    stage.Commit();
    const loop::MapStats& s = map.stats;
    std::printf(
        "map (%s): %zu wires (<= %d B each) from %zu wire points (%zu B raw); %zu non-wire "
        "points, %zu raw wire points kept; %d fragments rejected; separation P %.3f R %.3f; "
        "bridged %d sections (%.0f m), "
        "max error %.3f m\n",
        localizer::MapContentName(s.content), s.wires, s.bytes_per_wire_max, s.wire_points,
        s.raw_wire_cloud_bytes, s.tower_points, s.wire_cloud_points, s.rejected_fragments,
        s.separation.precision, s.separation.recall, s.reconstruction.bridged_sections,
        s.reconstruction.bridged_length_m, s.reconstruction.bridged_error_max_m);
    return 0;
}

}  // namespace spanbench::cli
