// spanbench score --world W (--flight F | --groundtruth GT.tum) --estimate E.tum [...]
// [--epoch S] [--json]
#include <filesystem>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "flight_input.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/json.hpp"
#include "spanbench/sim/rosbag.hpp"
#include "spanbench/sim/scoring.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/world_io.hpp"
#include "stat_text.hpp"

namespace spanbench::cli {
namespace {

// io::ReadTum's DataError (exit 2) names the file and line of anything malformed.
std::vector<io::StampedPose> ReadTrajectory(const std::string& path) { return io::ReadTum(path); }

}  // namespace

int RunScore(int argc, char** argv) {
    const Args args(argc, argv, {"world", "flight", "groundtruth", "estimate*", "epoch"}, {"json"});
    if (args.help()) {
        std::cout << "usage: spanbench score --world DIR (--flight DIR | --groundtruth FILE.tum) "
                     "--estimate FILE.tum [--estimate ...] [--epoch SECONDS] [--json]\n"
                     "Scores estimates against FLIGHT/groundtruth.tum (or a ground-truth TUM "
                     "file, such as a run folder's of spanbench run or demo) as evo_ape does "
                     "(no alignment), split into tower and span zones, plus KITTI drift. Every "
                     "frame of the estimate is scored (a run's report leaves out its start "
                     "hold).\n"
                     "--epoch SECONDS: the estimates are stamped from this epoch (a pipeline's on "
                     "a bag of spanbench export, whose stamps start at its --epoch, by default "
                     "1700000000); it is subtracted from their stamps before they are matched.\n";
        return 0;
    }
    if (args.Has("flight") == args.Has("groundtruth")) {
        throw UsageError("give one of --flight and --groundtruth");
    }
    const worlds::World world = worlds::LoadWorld(args.Require("world"));
    std::vector<io::StampedPose> gt;
    if (args.Has("flight")) {
        // The whole recording is checked (meta.yaml complete: true, every file), not its TUM.
        const auto flight = OpenRecordedFlight(args.Require("flight"));
        RequireWorldOfFlight(world, args.Require("world"), *flight);
        gt = flight->groundtruth();
    } else {
        gt = ReadTrajectory(args.Require("groundtruth"));
    }
    double epoch_s = 0.0;
    if (args.Has("epoch")) {
        const std::optional<std::int64_t> ns = sim::ParseBagEpoch(args.Require("epoch"));
        if (!ns) {
            throw UsageError("--epoch '" + args.Require("epoch") +
                             "': expected seconds since 1970 in [0, 4294967296), up to 9 "
                             "decimals");
        }
        epoch_s = double(*ns / 1000000000) + double(*ns % 1000000000) * 1e-9;
    }
    const std::vector<std::string> estimates = args.GetAll("estimate");
    if (estimates.empty()) throw UsageError("missing required option --estimate");
    std::string json = "{";
    for (std::size_t i = 0; i < estimates.size(); ++i) {
        std::vector<io::StampedPose> estimate = ReadTrajectory(estimates[i]);
        for (io::StampedPose& p : estimate) p.t -= epoch_s;
        const sim::Score s = sim::ScoreTrajectory(gt, estimate, &world);
        const std::string name = std::filesystem::path(estimates[i]).stem().string();
        if (args.Has("json")) {
            json += (i ? ", " : "") + loop::JsonQuote(name) + ": " + loop::ScoreJson(s);
            continue;
        }
        std::printf("%s: %zu frames (%d unmatched)\n", name.c_str(), s.frames.size(), s.unmatched);
        std::printf("  ATE [m]   all mean %s rmse %s max %s | tower %s | span %s\n",
                    StatText(s.ate_all, s.ate_all.mean).c_str(),
                    StatText(s.ate_all, s.ate_all.rmse).c_str(),
                    StatText(s.ate_all, s.ate_all.max).c_str(),
                    StatText(s.ate_tower, s.ate_tower.mean).c_str(),
                    StatText(s.ate_span, s.ate_span.mean).c_str());
        std::printf("  ARE [deg] all mean %s rmse %s max %s | tower %s | span %s\n",
                    StatText(s.are_all, s.are_all.mean).c_str(),
                    StatText(s.are_all, s.are_all.rmse).c_str(),
                    StatText(s.are_all, s.are_all.max).c_str(),
                    StatText(s.are_tower, s.are_tower.mean).c_str(),
                    StatText(s.are_span, s.are_span.mean).c_str());
        std::printf("  along-span [m] mean %s max %s; drift %.2f %% , %.3f deg/100 m\n",
                    StatText(s.along_span, s.along_span.mean).c_str(),
                    StatText(s.along_span, s.along_span.max).c_str(), s.trans_err_pct,
                    s.rot_err_deg_per_100m);
    }
    if (args.Has("json")) std::cout << json << "}\n";
    return 0;
}

}  // namespace spanbench::cli
