// The closed loop in memory: each flight is simulated frame by frame and every frame goes to
// every method as it comes; files are outputs only.
#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "experiment_cache.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/progress.hpp"
#include "spanbench/loop/report.hpp"
#include "spanbench/loop/snapshot.hpp"
#include "spanbench/plot/error_plot.hpp"
#include "spanbench/plot/stanford_plot.hpp"
#include "spanbench/sim/recorder.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

void WriteEstimates(const std::string& dir, const std::vector<MethodRun>& runs) {
    for (const MethodRun& r : runs) io::WriteTum(dir + "/estimate_" + r.name + ".tum", r.estimate);
    io::WriteTextAtomically(dir + "/timing.csv", TimingCsv(runs));
}

std::vector<Estimate> EstimatesOf(const std::vector<MethodRun>& runs) {
    std::vector<Estimate> out;
    for (const MethodRun& r : runs) out.push_back({r.name, r.estimate});
    return out;
}

void ErrorPlot(const worlds::World& world, const sim::FlightRecord& record,
               const std::vector<MethodRun>& runs, const std::string& png) {
    plot::PlotInput in;
    in.groundtruth = record.groundtruth;
    in.estimates = EstimatesOf(runs);
    in.tower_zones = plot::TowerZoneIntervals(world, in.groundtruth);
    plot::ErrorPlot(in, png);
}

void StanfordPlot(const std::vector<MethodResult>& methods, const IntegritySettings& s,
                  const std::string& png) {
    plot::StanfordInput in;
    in.horizontal_alert_m = s.horizontal_alert_m;
    in.vertical_alert_m = s.vertical_alert_m;
    for (const MethodResult& m : methods) {
        const IntegrityResult& g = m.integrity;
        in.horizontal.push_back({m.name, g.horizontal_error_m, g.horizontal_level_m});
        in.vertical.push_back({m.name, g.vertical_error_m, g.vertical_level_m});
    }
    plot::StanfordPlot(in, png);
}

void Snapshot(const worlds::World& world, const sim::FlightRecord& record,
              const sim::RecordedFrame& frame, const std::vector<MethodRun>& runs,
              const std::string& png) {
    Snapshots snapshots(
        world, &record,
        [&frame](int k) {
            if (k != frame.index) throw InputError("frame " + std::to_string(k) + " not kept");
            return frame;
        },
        EstimatesOf(runs));
    SnapshotSpec spec;
    spec.view = "chase";
    spec.frame = frame.index;
    render::Renderer renderer;
    WriteSnapshot(snapshots, spec, DefaultRenderOptions(), renderer, png);
}

// The inspection flight of grid point `p`: the flight file with the point's changes.
sim::FlightSetup InspectionSetup(const ExperimentConfig& c, const Inputs& in, const GridPoint& p,
                                 const worlds::World& world, const std::string& world_dir) {
    const PointSettings& s = p.settings;
    sim::FlightSetup setup{in.lidar, in.imu, FlightOf(c, in, p, world), s.frames.value_or(c.frames),
                           world_dir};
    sim::FlightConfig& f = setup.flight;
    f.speed_kmh = s.speed_kmh.value_or(f.speed_kmh);
    f.height_offset_m = s.height_offset_m.value_or(f.height_offset_m);
    f.lateral_offset_m = s.lateral_offset_m.value_or(f.lateral_offset_m);
    f.faults.missing_fraction = s.missing_fraction.value_or(f.faults.missing_fraction);
    f.seed = s.seed.value_or(f.seed);
    f.start_hold_s = s.start_hold_s.value_or(f.start_hold_s);
    setup.conditions = ConditionsOf(c, in, p).Inspection();
    return setup;
}

RunResult RunInspection(const ExperimentConfig& c, const Inputs& in, const GridPoint& point,
                        const CachedWorld& cached_world, const CachedMap& cached_map,
                        const std::string& out, const RunOptions& o, SimSummary& sim) {
    const worlds::World& world = cached_world.world;
    const localizer::PriorMap& map = cached_map.map.map;
    const std::pair<double, double> mapped = cached_map.map.stats.chainage_m;
    const std::string dir = out + "/" + point.name;
    fs::create_directories(dir);
    const sim::FlightSetup setup = InspectionSetup(
        c, in, point, world, (o.final_out.empty() ? out : o.final_out) + "/" + cached_world.dir);
    RunResult run;
    run.point = point;
    run.world_dir = cached_world.dir;
    run.map_dir = cached_map.dir;
    run.speed_kmh = setup.flight.speed_kmh;
    run.missing_fraction = setup.flight.faults.missing_fraction;
    {
        YAML::Emitter e;
        e << sim::FlightConfigToYaml(setup.flight);
        io::WriteTextAtomically(dir + "/flight.yaml", std::string(e.c_str()) + "\n");
    }
    const auto flight = Fly(world, setup, c.flight);
    const sim::FlightRecord& record = flight->record();
    // A written snapshot_frame beyond this run of the whole flight is refused, never moved.
    if (c.snapshot_frame_line > 0 && c.snapshot_frame >= record.frames) {
        throw config::ConfigError(c.snapshot_frame_file, c.snapshot_frame_line, "snapshot_frame",
                                  "out of range: must be -1 (no snapshot) or below the " +
                                      std::to_string(record.frames) + " frames of run '" +
                                      point.name + "'");
    }
    // Localization in a known map: a run that leaves the mapped stretch is refused, not scored.
    const auto [begin_m, end_m] = ChainageRange(world, record.groundtruth);
    const auto [mapped_begin_m, mapped_end_m] = mapped;
    if (begin_m < mapped_begin_m - 1.0 || end_m > mapped_end_m + 1.0) {
        char why[256];
        std::snprintf(why, sizeof(why),
                      "run '%s' flies chainage %.0f..%.0f m, outside the mapped %.0f..%.0f m "
                      "(extend the mapping flight or shorten the run)",
                      point.name.c_str(), begin_m, end_m, mapped_begin_m, mapped_end_m);
        throw InputError(c.flight + ": " + why);
    }
    std::optional<sim::FlightWriter> writer;
    if (o.record) writer.emplace(dir + "/flight");
    std::vector<std::unique_ptr<MethodRunner>> runners;
    for (const std::string& m : c.methods) {
        MethodSpec spec;
        spec.name = m;
        spec.config_file = c.localizer_configs + "/" + m + ".yaml";
        for (const MethodVariant& v : c.variants) {
            if (v.name == m) spec.config = v.config;
        }
        for (const ExternalMethod& x : c.external) {
            if (x.name == m) spec.factory = o.external_methods.at(x.target);
        }
        runners.push_back(std::make_unique<MethodRunner>(spec, map, record));
    }
    BoundOptions bound_options;
    // The simulator's measurement model: this sensor's range noise and footprint, this
    // flight's SNR model and crowns (bound_noise.hpp).
    SetSensor(&bound_options, setup.lidar, setup.conditions.returns);
    // Exactly what the map holds, each wire, tower, tree and ground tile with its own error
    // against the truth (trees and ground on a `full` map: what its cloud keeps).
    bound_options.map = MeasureMapErrors(map, flight->world(), bound_options.tower_normal_search_m);
    bound_options.terrain = cached_map.content == localizer::MapContent::kFull;
    bound_options.trees = bound_options.terrain;
    // The ground of a `full` map none of whose points measure it: the mapping noise as
    // configured (with measured tiles, a tile without points gives nothing).
    const MapNoise& noise = c.map_noise;
    bound_options.map_error_m = std::hypot(
        noise.frame_sigma_m, noise.model == MapNoiseModel::kSurvey ? noise.vertical_sigma_m : 0.0);
    // The IMU's turn-on biases as the flight draws them: unknown to every estimator. Its noise
    // densities are the flight's (setup.imu, as SimulateImu draws them); the start state is
    // the true pose every method is given (LocalizerInitOf).
    bound_options.accel_bias_prior_mps2 = setup.conditions.sensor.accel_bias_sigma_mps2;
    bound_options.gyro_bias_prior_radps = setup.conditions.sensor.gyro_bias_sigma_radps;
    BoundRecursion bound(flight->world(), record, setup.imu, bound_options);
    const int snapshot = c.snapshot_frame < 0 ? -1 : std::min(c.snapshot_frame, record.frames - 1);
    sim::RecordedFrame kept;
    const auto progress = Progress(o.progress, point.name);
    for (int k = 0; k < record.frames; ++k) {
        sim::RecordedFrame frame = flight->Next();
        if (writer) writer->Write(frame);
        for (auto& r : runners) r->Process(frame);
        bound.Add(frame);
        if (k == snapshot) kept = std::move(frame);
        if (progress) progress(k + 1, record.frames);
    }
    const sim::RecordResult& stats = flight->stats();
    if (writer)
        writer->Finish(world, setup, flight->exact_record(), stats, o.threads, flight->sway());
    sim.frames += stats.frames;
    sim.rays += stats.rays;
    sim.raycast_s += stats.raycast_s;
    sim.firings += stats.firings;
    sim.sensor_firings_per_s = setup.lidar.firings_per_s();

    std::vector<MethodRun> runs;
    for (auto& r : runners) runs.push_back(r->run());
    // Plots and pictures show the estimates as their files hold them.
    std::vector<MethodRun> stored = runs;
    for (MethodRun& r : stored) r.estimate = StoredEstimate(r);
    io::WriteTum(dir + "/groundtruth.tum", flight->exact_record().groundtruth);
    io::WriteTextAtomically(dir + "/bound.csv", BoundCsv(bound.frames()));
    WriteEstimates(dir, runs);
    // The start hold (at rest, the IMU's alignment) is not part of the pass: not scored.
    const int hold_frames = std::min(
        std::max(0, record.frames - 2),
        static_cast<int>(std::ceil(setup.flight.start_hold_s / record.scan_period_s - 1e-9)));
    const ScoreSettings settings{setup.flight.speed_kmh / 3.6, c.confident_error_m,
                                 std::max(c.score_first_frame, hold_frames), c.integrity};
    // The bound over the frames the score counts (ScoreRun's first scored frame on).
    const int first_scored =
        std::min<int>(settings.first_frame, static_cast<int>(bound.frames().size()) - 2);
    run.bound = bound.Summary(first_scored > 0 ? bound.frames()[first_scored].t : -1e300);
    for (const MethodRun& r : runs) {
        run.methods.push_back(ScoreRun(r, record.groundtruth, world, settings));
    }
    ErrorPlot(world, record, stored, dir + "/errors.png");
    StanfordPlot(run.methods, c.integrity, dir + "/stanford.png");
    if (snapshot >= 0) Snapshot(world, record, kept, stored, dir + "/snapshot.png");
    std::fprintf(stderr, "[run] %s: %d frames, %zu methods\n", point.name.c_str(), record.frames,
                 runs.size());
    return run;
}

}  // namespace

// A scored frame for the track-loss rule: the span direction as the score splits the error
// (sim/scoring.cpp: in a tower zone, the span that leaves the tower).
TrackFrame TrackFrameOf(const FrameLog& f, const Eigen::Vector3d& e, bool degraded,
                        const Eigen::Vector3d& p_true, const worlds::World& world) {
    TrackFrame t;
    t.t = f.t;
    t.error = e;
    t.lost = f.status == localizer::Status::kLost;
    t.degraded = degraded;
    t.has_covariance = f.has_covariance;
    t.covariance = f.position_covariance;
    if (world.towers.size() >= 2) {
        t.zone = world.ZoneAt(p_true.head<2>());
        const int s = std::min<int>(t.zone.index, static_cast<int>(world.towers.size()) - 2);
        t.span_dir = (world.towers[s + 1].base - world.towers[s].base).head<2>().normalized();
    }
    return t;
}

MethodResult ScoreRun(const MethodRun& run, const std::vector<io::StampedPose>& groundtruth,
                      const worlds::World& world, const ScoreSettings& settings) {
    MethodResult m;
    m.name = run.name;
    sim::ScoreOptions options;
    options.cruise_speed_mps = settings.cruise_speed_mps;
    std::vector<io::StampedPose> estimate = StoredEstimate(run);
    // Scored from frame `first_frame` on (every method ran from the start), at most from the
    // run's last two frames (a grid's `frames` may be shorter).
    const int first = std::min<int>(settings.first_frame, static_cast<int>(run.log.size()) - 2);
    const double t0 = first > 0 ? run.log[first].t : -1e300;
    estimate.erase(std::remove_if(estimate.begin(), estimate.end(),
                                  [t0](const io::StampedPose& p) { return p.t < t0; }),
                   estimate.end());
    m.score = sim::ScoreTrajectory(groundtruth, estimate, &world, options);
    for (const FrameLog& f : run.log) {
        if (f.t >= t0) m.frame_ms.push_back(f.wall_ms);
    }
    // Integrity and consistency over the scored frames (estimates and log share frame order):
    // protection levels from the reported covariance (none without), the position's NEES.
    double nees_sum = 0.0;
    int nees_frames = 0;
    m.integrity.settings = settings.integrity;
    const std::size_t skipped = run.log.size() - m.frame_ms.size();
    std::vector<TrackFrame> track;
    std::size_t scored = 0;
    for (std::size_t k = skipped; k < run.log.size() && k - skipped < estimate.size(); ++k) {
        const FrameLog& f = run.log[k];
        const auto gt =
            std::lower_bound(groundtruth.begin(), groundtruth.end(), f.t,
                             [](const io::StampedPose& p, double t) { return p.t < t; });
        if (gt == groundtruth.end() || std::abs(gt->t - f.t) > 1e-6) continue;
        const Eigen::Vector3d e = estimate[k - skipped].T.translation() - gt->T.translation();
        ProtectionLevels pl;
        if (f.has_covariance) {
            pl = LevelsOf(f.position_covariance, settings.integrity.risk);
            const Eigen::LDLT<Eigen::Matrix3d> ldlt(f.position_covariance);
            if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all()) {
                nees_sum += e.dot(ldlt.solve(e)) / 3.0;
                ++nees_frames;
            }
        }
        const int ok_before = m.integrity.ok_frames;
        const int degraded_before = m.integrity.degraded_frames;
        AddFrame(m.integrity, e, pl, f.status == localizer::Status::kLost, settings.integrity);
        const bool ok = m.integrity.ok_frames > ok_before;
        m.confidently_wrong_frames += ok && e.norm() > settings.confident_error_m;
        track.push_back(TrackFrameOf(f, e, m.integrity.degraded_frames > degraded_before,
                                     gt->T.translation(), world));
        while (scored < m.score.frames.size() && m.score.frames[scored].t < f.t - 1e-6) ++scored;
        if (scored < m.score.frames.size())
            track.back().distance_m = m.score.frames[scored].distance_m;
    }
    m.track_loss = FindTrackLoss(track, settings.integrity.horizontal_alert_m,
                                 settings.integrity.vertical_alert_m);
    if (nees_frames > 0) m.nees = nees_sum / nees_frames;
    m.lost_frames = m.integrity.lost_frames;
    m.degraded_frames = m.integrity.degraded_frames;
    return m;
}

void CheckExternalMethods(const ExperimentConfig& c, const RunOptions& o) {
    // A Python method runs only where its caller supplies it (the Python module), never
    // silently skipped.
    for (const ExternalMethod& x : c.external) {
        if (!o.external_methods.count(x.target)) {
            throw config::ConfigError(
                x.file, x.line, "methods",
                x.target +
                    " is a Python method: run this experiment through the Python module "
                    "(spanbench.run_experiment, docs/python.md)");
        }
    }
}

ExperimentResult RunExperiment(const ExperimentConfig& c, const std::string& out,
                               const RunOptions& o) {
    const bool shard = o.shard_count > 0;
    if (shard && (o.shard_index < 1 || o.shard_index > o.shard_count)) {
        throw InputError("shard " + std::to_string(o.shard_index) + "/" +
                         std::to_string(o.shard_count) + ": K must be in 1..N");
    }
    CheckExternalMethods(c, o);
    const Inputs in = LoadInputs(c);
    fs::create_directories(out);
    fs::remove(out + "/report.json");  // a report is there only once the experiment is done
    fs::remove(out + "/report.md");
    const std::vector<GridPoint> points =
        shard ? ShardPoints(c.points, o.shard_index, o.shard_count) : c.points;
    ExperimentCache cache(c, in, points, out, o);
    ExperimentResult result;
    result.name = c.name;
    ReportDoc doc;
    doc.name = c.name;
    if (!c.paper.rows.empty()) doc.paper = c.paper;
    const auto grid_progress = o.progress ? StderrProgress("grid points") : nullptr;
    int done = 0;
    for (const GridPoint& p : points) {
        const CachedMap& map = cache.Map(p);
        if (result.runs.empty()) result.map = map.summary;
        bool known = false;
        for (const ReportMap& m : doc.maps) known = known || m.dir == map.dir;
        if (!known) doc.maps.push_back({map.dir, map.summary});
        result.runs.push_back(RunInspection(c, in, p, cache.World(p), map, out, o, result.sim));
        const std::string entry = RunEntryJson(result.runs.back());
        io::WriteTextAtomically(out + "/" + p.name + "/run.json", entry + "\n");
        doc.runs.push_back(ParseRunEntry(entry, p.name + "/run.json"));
        cache.Done(p);
        if (grid_progress) grid_progress(++done, int(points.size()));
    }
    doc.sim = result.sim;
    if (shard) {
        doc.partial = ShardInfo{
            o.shard_index, o.shard_count, static_cast<int>(c.points.size()), c.source_hash, {}};
        for (const GridPoint& p : c.points) doc.partial->names.push_back(p.name);
    }
    WriteReport(doc, out);
    return result;
}

}  // namespace spanbench::loop
