// spanbench map --world DIR --out DIR          (records its own mapping flight through sim)
// spanbench map --flight DIR --out DIR         (from an already recorded mapping flight)
// Aggregates the scans with ground-truth poses plus configurable map noise (standing in for the
// paper's SLAM-built map), builds the prior map (Sec. III) and scores it against the world.
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_adapter.hpp"
#include "map_truth.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/random.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::cli {
namespace {

// A per-frame pose error keyed by (seed, frame): the stand-in for SLAM map error.
Eigen::Isometry3d MapNoise(std::uint64_t seed, int frame, double sigma_m, double sigma_deg) {
    random::Stream rng(random::Key(seed, 0x4D4150, frame));
    Eigen::Vector3d t(rng.Normal(), rng.Normal(), rng.Normal());
    Eigen::Vector3d r(rng.Normal(), rng.Normal(), rng.Normal());
    r *= sigma_deg * M_PI / 180.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (r.norm() > 0) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    T.translation() = sigma_m * t;
    return T;
}

std::string RecordMappingFlight(const Args& args, const std::string& out) {
    sim::RecordOptions o;
    o.world_dir = args.Require("world");
    o.out_dir = out + "/mapping_flight";
    o.flight =
        sim::LoadFlightConfigFile(args.Get("mapping-flight", "configs/flights/mapping.yaml"));
    o.lidar = sim::LoadLidarConfigFile(args.Get("sensor", "configs/sensors/vlp16.yaml"));
    o.imu = sim::LoadImuConfigFile(args.Get("imu", "configs/imus/adis16448.yaml"));
    o.max_frames = args.GetInt("frames", -1);
    o.threads = args.GetInt("threads", tbb::info::default_concurrency());
    const worlds::World world = worlds::LoadWorld(o.world_dir);
    const sim::RecordResult r = sim::RecordFlight(world, o);
    std::fprintf(stderr, "mapping flight: %d frames recorded to %s\n", r.frames, o.out_dir.c_str());
    return o.out_dir;
}

}  // namespace

int RunMap(int argc, char** argv) {
    const Args args(argc, argv,
                    {"world", "flight", "out", "config", "map-noise-m", "map-noise-deg", "seed",
                     "frames", "threads", "mapping-flight", "sensor", "imu"},
                    {});
    if (args.help()) {
        std::cout
            << "usage: spanbench map (--world DIR | --flight DIR) --out DIR\n"
               "         [--config configs/localizer/map.yaml] [--map-noise-m 0.02]\n"
               "         [--map-noise-deg 0.05] [--seed N] [--frames N] [--threads N]\n"
               "         [--mapping-flight configs/flights/mapping.yaml] [--sensor ..] [--imu ..]\n"
               "--world records a mapping flight into OUT/mapping_flight first; --flight uses\n"
               "a recorded one. Writes OUT/map.yaml, OUT/towers.pcd and OUT/map_stats.json.\n";
        return 0;
    }
    if (args.Has("world") == args.Has("flight")) throw UsageError("give one of --world, --flight");
    const std::string out = args.Require("out");
    const int threads = args.GetInt("threads", tbb::info::default_concurrency());
    if (threads < 1) throw UsageError("--threads must be >= 1");
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    localizer::MapBuildConfig config;
    const std::string config_file = args.Get("config", "configs/localizer/map.yaml");
    if (args.Has("config") || std::filesystem::exists(config_file)) {
        config::Reader r = config::Reader::FromFile(config_file);
        config = localizer::LoadMapBuildConfig(r);
    }
    const double noise_m = args.GetDouble("map-noise-m", 0.02);
    const double noise_deg = args.GetDouble("map-noise-deg", 0.05);
    if (noise_m < 0 || noise_deg < 0) throw UsageError("map noise must be >= 0");
    const auto seed = static_cast<std::uint64_t>(args.GetInt("seed", 1));
    if (args.Has("frames") && args.GetInt("frames", 0) < 1)
        throw UsageError("--frames must be >= 1");
    std::filesystem::create_directories(out);
    const std::string flight_dir =
        args.Has("world") ? RecordMappingFlight(args, out) : args.Get("flight", "");
    const FlightAdapter adapter(flight_dir);  // exit 2 unless a complete recording
    const sim::FlightReader& flight = adapter.reader();
    int frames = flight.frame_count();
    if (args.Has("frames")) frames = std::min(frames, args.GetInt("frames", frames));

    // Aggregate: each point with the ground-truth pose at its own time (deskewed), then the
    // frame's map noise. Labels are kept only to score the separation.
    std::vector<Eigen::Vector3f> points;
    std::vector<std::uint8_t> truth;
    for (int k = 0; k < frames; ++k) {
        const sim::RecordedFrame f = flight.Frame(k);
        const Eigen::Isometry3d noise = MapNoise(seed, k, noise_m, noise_deg);
        for (const sim::ScanPoint& p : f.points) {
            const Eigen::Isometry3d T =
                noise * io::InterpolatePose(flight.trajectory(), f.t_start + p.time);
            points.push_back((T * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
            const auto label = static_cast<worlds::Label>(p.label);
            truth.push_back(label == worlds::Label::kConductor ||
                            label == worlds::Label::kShieldWire);
        }
        if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r  aggregate %d/%d", k + 1, frames);
    }
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
    const localizer::MapBuildResult r = localizer::BuildPriorMap(points, config);
    localizer::SaveMap(r.map, out);
    const localizer::SeparationScore s = localizer::ScoreSeparation(r.is_wire, truth);
    std::size_t true_wire_points = 0;
    for (auto t : truth) true_wire_points += t;
    int max_bytes = 0;
    for (const auto& w : r.map.wires) max_bytes = std::max(max_bytes, w.bytes());
    WireTruthReport truth_report;
    if (!flight.world_dir().empty() &&
        std::filesystem::exists(flight.world_dir() + "/world.yaml")) {
        truth_report = CompareWithWorld(r, points, worlds::LoadWorld(flight.world_dir()));
    }
    char json[2048];
    std::snprintf(json, sizeof(json),
                  "{\"schema\": \"spanbench.map_stats/1\", \"points\": %zu, \"frames\": %d,\n"
                  " \"wires\": %zu, \"bytes_per_wire_max\": %d, \"raw_wire_cloud_bytes\": %zu,\n"
                  " \"wire_points\": %zu, \"true_wire_points\": %zu, \"tower_points\": %zu,\n"
                  " \"separation\": {\"precision\": %.4f, \"recall\": %.4f},\n"
                  " \"reconstruction\": {\"matched_wires\": %d, \"fit_error_max_m\": %.4f,\n"
                  "   \"error_vs_truth_mean_m\": %.4f, \"error_vs_truth_max_m\": %.4f,\n"
                  "   \"bridged_sections\": %d, \"bridged_length_m\": %.1f,\n"
                  "   \"bridged_error_mean_m\": %.4f, \"bridged_error_max_m\": %.4f},\n"
                  " \"map_noise\": {\"sigma_m\": %g, \"sigma_deg\": %g, \"seed\": %llu}}\n",
                  points.size(), frames, r.map.wires.size(), max_bytes, r.raw_wire_bytes,
                  r.wire_points, true_wire_points, r.map.towers.size(), s.precision, s.recall,
                  truth_report.matched, truth_report.fit_error_max_m, truth_report.error_mean_m,
                  truth_report.error_max_m, truth_report.bridged_sections,
                  truth_report.bridged_length_m, truth_report.bridged_error_mean_m,
                  truth_report.bridged_error_max_m, noise_m, noise_deg,
                  static_cast<unsigned long long>(seed));
    io::WriteTextAtomically(out + "/map_stats.json", json);
    std::printf(
        "map: %zu wires (<= %d B each) from %zu wire points (%zu B raw); %zu tower/terrain "
        "points; separation P %.3f R %.3f; bridged %d sections (%.0f m), max error %.3f m\n",
        r.map.wires.size(), max_bytes, r.wire_points, r.raw_wire_bytes, r.map.towers.size(),
        s.precision, s.recall, truth_report.bridged_sections, truth_report.bridged_length_m,
        truth_report.bridged_error_max_m);
    return 0;
}

}  // namespace spanbench::cli
