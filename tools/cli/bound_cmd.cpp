// spanbench bound --world W --flight F [--map M] [--map-error-m S] [--forget-after-s T]
//                 [--out bound.csv]
// The posterior Cramér–Rao bound of a recorded flight (loop/bound.hpp): per-frame σ along the
// span, lateral and vertical, and their rms over the span frames.
#include <yaml-cpp/yaml.h>

#include <algorithm>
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
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/bound.hpp"
#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/return_effects.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::cli {

int RunBound(int argc, char** argv) {
    const Args args(argc, argv,
                    {"world", "flight", "map", "map-error-m", "forget-after-s", "position-prior-m",
                     "velocity-prior-mps", "attitude-prior-deg", "monte-carlo", "out", "threads"},
                    {"force"});
    if (args.help()) {
        std::cout
            << "usage: spanbench bound --world DIR --flight DIR [--map DIR] [--map-error-m 0]\n"
               "                       [--forget-after-s 5] [--out bound.csv [--force]]\n"
               "Posterior Cramér-Rao bound of a 15-state IMU + returns filter along the\n"
               "flight's true trajectory (the IMU, sensor and returns model of its\n"
               "meta.yaml: range noise along the beam, the footprint across it): σ\n"
               "along the span, lateral, vertical per frame; rms over the span frames.\n"
               "Each map element's offset is a state while in view (persistent).\n"
               "  --map DIR           only the wires and towers this map holds count, each\n"
               "                      with its own error against the world's truth (on a\n"
               "                      `full` map trees and ground tiles too)\n"
               "  --map-error-m S     σ per axis of every element without its own [m]\n"
               "  --forget-after-s T  marginalise an element unseen this long (0: a new\n"
               "                      independent map error at every scan)\n"
               "  --position-prior-m 0.01 --velocity-prior-mps 0.05 --attitude-prior-deg 0.01\n"
               "                      σ of the start state (the localizers start from the\n"
               "                      true pose and a finite-difference velocity); the IMU's\n"
               "                      turn-on bias σ are the recording's (meta.yaml conditions)\n"
               "  --monte-carlo N     N sampled error realisations of the optimal estimator\n"
               "                      of this model: percentiles of one flight's along-span\n"
               "                      rms over the bound's\n"
            << kForceHelp;
        return 0;
    }
    RefuseOutputOverInputs(args, "out", {"world", "flight", "map"});
    ClaimOutput(args, "out", kBoundOutput);
    const ThreadLimit threads(args);
    const worlds::World world = worlds::LoadWorld(args.Require("world"));
    const std::string dir = args.Require("flight");
    const std::unique_ptr<sim::FlightReader> flight = OpenRecordedFlight(dir);
    RequireWorldOfFlight(world, args.Require("world"), *flight);
    const std::string meta_path = dir + "/meta.yaml";
    const YAML::Node meta = YAML::LoadFile(meta_path);
    config::Reader imu_reader(meta["imu"], meta_path);
    config::Reader lidar_reader(meta["sensor"], meta_path);
    loop::BoundOptions o;
    // The recording's sensor, and its returns' physics (SNR model, crowns) when it had them.
    sim::ReturnEffectsConfig effects;
    if (meta["conditions"] && meta["conditions"]["returns"]) {
        config::Reader r(meta["conditions"]["returns"], meta_path, "conditions.returns");
        sim::LoadReturnEffects(r, &effects);
    }
    if (meta["conditions"] && meta["conditions"]["vegetation"]) {
        config::Reader r(meta["conditions"]["vegetation"], meta_path, "conditions.vegetation");
        sim::LoadVegetation(r, &effects);
    }
    loop::SetSensor(&o, sim::LoadLidarConfig(lidar_reader), effects);
    o.map_error_m = args.GetDouble("map-error-m", 0.0, 0.0, 100.0);
    o.forget_after_s = args.GetDouble("forget-after-s", o.forget_after_s, 0.0, 1e6);
    o.position_prior_m = args.GetDouble("position-prior-m", o.position_prior_m, 0.0, 1e6);
    o.velocity_prior_mps = args.GetDouble("velocity-prior-mps", o.velocity_prior_mps, 0.0, 1e6);
    o.attitude_prior_deg = args.GetDouble("attitude-prior-deg", o.attitude_prior_deg, 0.0, 180.0);
    o.monte_carlo_runs = args.GetInt("monte-carlo", 0, 0, 100000);
    // The IMU's turn-on biases as the recording's conditions drew them (none when ideal).
    if (meta["conditions"] && meta["conditions"]["imu"]) {
        const YAML::Node imu = meta["conditions"]["imu"];
        config::Reader r(imu, meta_path, "conditions.imu");
        double gyro_dps = 0.0, accel_mg = 0.0;
        r.Optional("gyro_bias_sigma_dps", &gyro_dps);
        r.Optional("accel_bias_sigma_mg", &accel_mg);
        o.gyro_bias_prior_radps = gyro_dps * M_PI / 180.0;
        o.accel_bias_prior_mps2 = accel_mg * 1e-3 * 9.80665;
    }
    if (args.Has("map")) {
        const localizer::PriorMap map = localizer::LoadMap(args.Get("map", ""));
        o.map = loop::MeasureMapErrors(map, world, o.tower_normal_search_m);
        o.terrain = map.content == localizer::MapContent::kFull;
        o.trees = o.terrain;
        for (const auto& [name, held] :
             {std::pair{"wire", &o.map->wires}, {"tower", &o.map->towers}}) {
            std::printf("map %ss (true id: σ per axis [m]):", name);
            for (const auto& [id, sigma] : *held) std::printf(" %d: %.4f", id, sigma);
            std::printf("\n");
        }
    }
    loop::BoundRecursion bound(world, flight->record(), sim::LoadImuConfig(imu_reader), o);
    const auto progress = ProgressBar("bound");
    for (int k = 0; k < flight->frame_count(); ++k) {
        bound.Add(flight->Next());
        if (progress) progress(k + 1, flight->frame_count());
    }
    if (args.Has("out"))
        io::WriteTextAtomically(args.Get("out", ""), loop::BoundCsv(bound.frames()));
    const loop::BoundSummary s = bound.Summary();
    std::printf("bound over %d span frames (rms): along %.3f m, lateral %.3f m, vertical %.3f m\n",
                s.span_frames, s.along_rms_m, s.lateral_rms_m, s.vertical_rms_m);
    if (!s.along_rms_runs_m.empty() && s.along_rms_m > 0.0) {
        std::vector<double> ratio;
        for (const double r : s.along_rms_runs_m) ratio.push_back(r / s.along_rms_m);
        std::sort(ratio.begin(), ratio.end());
        std::printf("optimal estimator, %zu runs: along rms / bound", ratio.size());
        for (const int pct : {5, 10, 25, 50, 75, 90, 95}) {
            std::printf(" p%d %.2f", pct,
                        ratio[std::min(ratio.size() - 1, ratio.size() * pct / 100)]);
        }
        std::printf("\n");
    }
    return 0;
}

}  // namespace spanbench::cli
