// The closed loop, composed from the subcommands: each step is the same code the user runs by
// hand (spanbench world, map, fly, localize, render, plot), so the report shows exactly that.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "experiment.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::cli {
namespace {

void Call(int (*command)(int, char**), const char* name, std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    std::cerr << "[run] spanbench " << name;
    for (const std::string& a : args) std::cerr << " " << a;
    std::cerr << "\n";
    const int rc = command(static_cast<int>(argv.size()), argv.data());
    const std::string what = std::string("spanbench ") + name + " exited " + std::to_string(rc);
    if (rc == 2) throw UsageError(what);  // bad input stays bad input (exit 2)
    if (rc != 0) throw std::runtime_error(what);
}

// The flight file with the run's overrides, written next to the run's outputs.
std::string FlightFileFor(const ExperimentConfig& c, const RunSpec& run, const std::string& dir,
                          RunResult* flown) {
    YAML::Node flight;
    try {
        flight = YAML::LoadFile(c.flight);
    } catch (const YAML::ParserException& e) {
        throw config::ConfigError(c.flight, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
    if (run.speed_kmh > 0.0) flight["speed_kmh"] = run.speed_kmh;
    if (run.missing_fraction >= 0.0) flight["faults"]["missing_fraction"] = run.missing_fraction;
    flown->speed_kmh = flight["speed_kmh"] ? flight["speed_kmh"].as<double>() : 0.0;
    const YAML::Node missing = flight["faults"]["missing_fraction"];
    flown->missing_fraction = missing ? missing.as<double>() : 0.0;
    YAML::Emitter e;
    e << flight;
    const std::string path = dir + "/flight.yaml";
    io::WriteTextAtomically(path, std::string(e.c_str()) + "\n");
    return path;
}

// wall_ms and status of `method`'s rows in timing.csv
// (method,frame,t,wall_ms,status,score,iterations).
void ReadTiming(const std::string& path, const std::string& method, MethodResult& m) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        if (f.size() < 5 || f[0] != method) continue;
        m.frame_ms.push_back(std::stod(f[3]));
        m.lost_frames += f[4] == "lost";
        m.degraded_frames += f[4] == "degraded";
    }
}

// sweep.csv (a row per run: speed, missing fraction, each method's mean ATE and ARE) and its
// plot against whichever of speed or missing fraction the runs vary.
std::string WriteSweep(const ExperimentResult& r, const std::string& out) {
    std::ostringstream csv;
    csv << "speed_kmh,missing_fraction";  // numbers only: rows are the runs in order
    std::string ys;
    for (const MethodResult& m : r.runs.front().methods) {
        csv << "," << m.name << "_ate_m," << m.name << "_are_deg";
        ys += (ys.empty() ? "" : ",") + m.name + "_ate_m";
    }
    csv << "\n";
    bool speeds_vary = false;
    for (const RunResult& run : r.runs) {
        speeds_vary = speeds_vary || run.speed_kmh != r.runs.front().speed_kmh;
        csv << run.speed_kmh << "," << run.missing_fraction;
        for (const MethodResult& m : run.methods) {
            csv << "," << m.score.ate_all.mean << "," << m.score.are_all.mean;
        }
        csv << "\n";
    }
    io::WriteTextAtomically(out + "/sweep.csv", csv.str());
    Call(RunPlot, "plot",
         {"--csv", out + "/sweep.csv", "--x", speeds_vary ? "speed_kmh" : "missing_fraction", "--y",
          ys, "--ylabel", "ATE mean [m]", "--out", out + "/sweep_ate.png"});
    return "sweep_ate.png";
}

}  // namespace

ExperimentResult RunExperiment(const ExperimentConfig& c, const std::string& out) {
    namespace fs = std::filesystem;
    fs::create_directories(out);
    ExperimentResult result;
    result.name = c.name;

    const worlds::World world = worlds::GenerateWorld(worlds::LoadWorldRecipeFile(c.world));
    worlds::SaveWorld(world, out + "/world");
    std::cerr << worlds::Summary(world);

    std::vector<std::string> map_args = {"--world",
                                         out + "/world",
                                         "--out",
                                         out + "/map",
                                         "--mapping-flight",
                                         c.mapping_flight,
                                         "--sensor",
                                         c.sensor,
                                         "--imu",
                                         c.imu,
                                         "--map-noise-m",
                                         std::to_string(c.map_noise_m),
                                         "--map-noise-deg",
                                         std::to_string(c.map_noise_deg)};
    if (c.mapping_frames > 0)
        map_args.insert(map_args.end(), {"--frames", std::to_string(c.mapping_frames)});
    Call(RunMap, "map", map_args);
    const YAML::Node stats = YAML::LoadFile(out + "/map/map_stats.json");
    result.map.wires = stats["wires"].as<int>();
    result.map.bytes_per_wire_max = stats["bytes_per_wire_max"].as<int>();
    result.map.raw_wire_cloud_bytes = stats["raw_wire_cloud_bytes"].as<long long>();
    result.map.separation_precision = stats["separation"]["precision"].as<double>();
    result.map.separation_recall = stats["separation"]["recall"].as<double>();

    for (const RunSpec& spec : c.runs) {
        const std::string dir = out + "/" + spec.name;
        fs::create_directories(dir);
        RunResult run;
        run.spec = spec;
        const std::string flight_yaml = FlightFileFor(c, spec, dir, &run);
        const int frames = spec.frames > 0 ? spec.frames : c.frames;
        std::vector<std::string> fly = {"--world",  out + "/world", "--flight", flight_yaml,
                                        "--sensor", c.sensor,       "--imu",    c.imu,
                                        "--out",    dir + "/flight"};
        if (frames > 0) fly.insert(fly.end(), {"--frames", std::to_string(frames)});
        Call(RunFly, "fly", fly);
        const YAML::Node meta = YAML::LoadFile(dir + "/flight/meta.yaml");
        result.sim.frames += meta["sim"]["frames"].as<long long>();
        result.sim.rays += meta["sim"]["rays"].as<long long>();
        result.sim.raycast_s += meta["sim"]["raycast_s"].as<double>();
        result.sim.firings += meta["sim"]["firings"].as<long long>();
        // The sensor's firing rate from this run's own figures: firings/s over real-time factor.
        const double sensor_firings_per_s =
            meta["sim"]["firings_per_s"].as<double>() / meta["sim"]["realtime_factor"].as<double>();
        result.sim.realtime_factor =
            result.sim.firings / result.sim.raycast_s / sensor_firings_per_s;

        const auto gt = io::ReadTum(dir + "/flight/groundtruth.tum");
        std::vector<std::string> plot = {"--flight",     dir + "/flight", "--world",
                                         out + "/world", "--out",         dir + "/errors.png"};
        std::vector<std::string> render = {
            "--world", out + "/world", "--flight", dir + "/flight",
            "--view",  "chase",        "--out",    dir + "/snapshot.png"};
        fs::remove(dir + "/timing.csv");
        for (const std::string& method : c.methods) {
            Call(RunLocalize, "localize",
                 {"--map", out + "/map", "--flight", dir + "/flight", "--method", method, "--out",
                  dir, "--config", c.localizer_configs + "/" + method + ".yaml"});
            const std::string est = dir + "/estimate_" + method + ".tum";
            MethodResult m;
            m.name = method;
            m.score = sim::ScoreTrajectory(gt, io::ReadTum(est), &world);
            ReadTiming(dir + "/timing.csv", method, m);
            run.methods.push_back(m);
            plot.insert(plot.end(), {"--estimate", est});
            render.insert(render.end(), {"--estimate", est});
        }
        Call(RunPlot, "plot", plot);
        const int frame = std::min<int>(c.snapshot_frame, static_cast<int>(gt.size()) - 1);
        if (c.snapshot_frame >= 0) {
            render.insert(render.end(), {"--frame", std::to_string(frame)});
            Call(RunRender, "render", render);
        }
        result.runs.push_back(run);
    }

    std::vector<std::string> figures;
    if (result.runs.size() > 1) figures.push_back(WriteSweep(result, out));
    for (const RunSpec& spec : c.runs) {
        figures.push_back(spec.name + "/errors.png");
        if (c.snapshot_frame >= 0) figures.push_back(spec.name + "/snapshot.png");
    }
    io::WriteTextAtomically(out + "/report.json", ReportJson(result));
    io::WriteTextAtomically(out + "/report.md", ReportMarkdown(result, figures));
    return result;
}

}  // namespace spanbench::cli
