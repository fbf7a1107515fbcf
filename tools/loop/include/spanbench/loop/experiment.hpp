// The closed loop as one call (spanbench run / spanbench demo): world → mapping flight → prior
// map → inspection flights → every method, frame by frame in memory → scores against ground
// truth → report.json/report.md, estimates, error plots and a snapshot. Scans reach the disk
// only with RunOptions::record.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "spanbench/loop/bound.hpp"
#include "spanbench/loop/grid.hpp"
#include "spanbench/loop/integrity.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/loop/paper.hpp"
#include "spanbench/loop/track_loss.hpp"
#include "spanbench/sim/scoring.hpp"

namespace spanbench::loop {

/// A method run under its own name with some of its config's keys overridden (an ablation):
/// `methods: [secant_plus, {name: secant_plus_rigid, method: secant_plus, set: {...}}]`.
struct MethodVariant {
    std::string name;    ///< as the report shows it
    std::string method;  ///< the built-in method
    /// <localizer_configs>/<method>.yaml with `set:` merged over it (maps key by key), loaded.
    localizer::MethodConfig config;
};

/// A `methods:` entry naming a localizer that is not built in, `python:module.Class` (or
/// `{name, method: python:module.Class}`): run only where the caller supplies its factory
/// (RunOptions::external_methods; the Python module does, the CLI refuses it).
struct ExternalMethod {
    std::string name;    ///< as the report shows it (the class's name unless `name:` is given)
    std::string target;  ///< "python:module.Class" as written
    std::string file;    ///< where it is written, for errors
    int line = 0;
};

/// The prefix of an external method's `methods:` entry.
constexpr const char* kPythonMethodPrefix = "python:";

struct ExperimentConfig {
    std::string name = "default";
    std::string world = "worlds/presets/default.yaml";
    std::string sensor = "configs/sensors/vlp16.yaml";
    std::string imu = "configs/imus/adis16448.yaml";
    std::string mapping_flight = "configs/flights/mapping.yaml";
    std::string flight = "configs/flights/inspect.yaml";
    /// Realistic unless an experiment names others (configs/conditions/ideal.yaml: ideal).
    std::string conditions = "configs/conditions/default.yaml";
    std::uint64_t world_sample_seed = 1;  ///< the sampler's seed for `world_sample` points
    std::string localizer_configs = "configs/localizer";  ///< <dir>/<method>.yaml, <dir>/map.yaml
    std::vector<std::string> methods = {"csm", "imu_csm", "ndt", "gicp", "secant"};
    std::vector<MethodVariant> variants;   ///< the `methods` entries that are variants
    std::vector<ExternalMethod> external;  ///< the `methods` entries that are not built in
    std::vector<RunSpec> runs;             ///< explicit named points (`runs:`)
    std::vector<GridAxis> grid;            ///< `grid:` keys in the order written
    std::vector<GridPoint> points;         ///< runs × grid, in grid order (loop/grid.hpp)
    std::string source_hash;               ///< of the experiment file's text (shards must agree)
    int frames = -1;                       ///< frames per inspection run (-1: the whole flight)
    int score_first_frame = 0;             ///< scores, times and integrity from this frame on
    int mapping_frames = -1;               ///< frames of the mapping flight (-1: all)
    /// The mapping poses' error (loop/map.hpp): a survey trajectory or independent per frame.
    MapNoise map_noise;
    /// What the prior map holds beside the wires (overrides map.yaml's `content`).
    localizer::MapContent map_content = localizer::MapContent::kFull;
    int snapshot_frame = 60;  ///< frame of each run drawn in snapshot.png (-1: none)
    /// Where a written `snapshot_frame` is, so a run of the whole flight that is shorter is
    /// refused naming it; line 0: not written (the default, frame 60 or a shorter run's last).
    std::string snapshot_frame_file;
    int snapshot_frame_line = 0;
    /// A frame this far off while its status says ok is "confidently wrong" (integrity).
    double confident_error_m = 3.0;
    /// Protection levels' integrity risk and the alert limits (`integrity:`).
    IntegritySettings integrity;
    /// The paper's figures to print beside ours (`paper:`; no rows: none).
    PaperReference paper;
};

/// Throws config::ConfigError (file:line: key) on bad input.
ExperimentConfig LoadExperimentConfigFile(const std::string& path,
                                          std::size_t max_points = kDefaultMaxGridPoints);

struct RunOptions {
    bool record = false;    ///< write every flight's scans (map/mapping_flight, <run>/flight)
    int threads = 0;        ///< recorded in meta.yaml (the caller owns tbb::global_control)
    bool progress = false;  ///< progress bars on stderr
    /// Shard K of N (1-based): grid points K, K+N, ... and a partial report. 0/0: unsharded.
    int shard_index = 0, shard_count = 0;
    /// The name the output directory gets once complete (when `out` is a staging directory):
    /// recordings refer to the world there. Empty: `out` itself.
    std::string final_out;
    /// The factories of the experiment's external methods, by ExternalMethod::target. One
    /// missing is bad input (config::ConfigError naming the entry), refused before any work.
    std::map<std::string, LocalizerFactory> external_methods;
};

struct MethodResult {
    std::string name;
    sim::Score score;
    std::vector<double> frame_ms;
    /// Scored frames by one rule for every method (loop/integrity.hpp): lost as the method
    /// says, degraded where a protection level reaches its alert limit.
    int lost_frames = 0;
    int degraded_frames = 0;
    int confidently_wrong_frames = 0;  ///< error > confident_error_m with status ok
    IntegrityResult integrity;
    /// Mean position NEES per degree of freedom (eᵀP⁻¹e / 3; 1 = consistent) over the frames
    /// with a covariance; < 0 when the method reports none.
    double nees = -1.0;
    TrackLoss track_loss;  ///< where it first lost track, and why (loop/track_loss.hpp)
};

struct ScoreSettings {
    double cruise_speed_mps = 0.0;   ///< the flight's cruise speed (0: its largest speed)
    double confident_error_m = 3.0;  ///< integrity threshold
    int first_frame = 0;             ///< frames before it are run but not scored
    IntegritySettings integrity;
};

struct RunResult {
    GridPoint point;
    BoundSummary bound;              ///< this flight's (approximate) bound (loop/bound.hpp)
    double speed_kmh = 0.0;          ///< as flown
    double missing_fraction = 0.0;   ///< as flown
    std::string world_dir, map_dir;  ///< relative to the experiment's out dir
    std::vector<MethodResult> methods;
};

struct SimSummary {
    long long frames = 0, rays = 0, firings = 0;
    double raycast_s = 0.0;
    double sensor_firings_per_s = 0.0;  ///< the sensor's own rate
    double realtime_factor() const {    ///< firings/s over all runs / the sensor's firings/s
        return raycast_s > 0 && sensor_firings_per_s > 0
                   ? firings / raycast_s / sensor_firings_per_s
                   : 0.0;
    }
};

struct MapSummary {
    int wires = 0;
    int bytes_per_wire_max = 0;
    long long raw_wire_cloud_bytes = 0;
    double separation_precision = 0.0, separation_recall = 0.0;
};

struct ExperimentResult {
    std::string name;
    SimSummary sim;
    MapSummary map;  ///< of the first run's map
    std::vector<RunResult> runs;
};

/// Scores one method's run against the flight's ground truth (zones from `world`).
MethodResult ScoreRun(const MethodRun& run, const std::vector<io::StampedPose>& groundtruth,
                      const worlds::World& world, const ScoreSettings& settings = {});

/// A run's object in report.json's `runs` (also its folder's run.json), as report.json lays it
/// out (loop/report.hpp assembles the report from these texts).
std::string RunEntryJson(const RunResult& run);
/// The per-method object of report.json and `spanbench score --json`.
std::string ScoreJson(const sim::Score& score);

/// Refuses an experiment whose external methods (a Python one) `options` has no factory for:
/// a config::ConfigError naming the first such entry's file and line. RunExperiment checks it
/// first; a caller that prints before running checks it sooner.
void CheckExternalMethods(const ExperimentConfig& config, const RunOptions& options);

/// Runs the experiment's points (or a shard's) into `out_dir`; progress lines go to stderr. Throws
/// loop::InputError or config::ConfigError on bad input.
ExperimentResult RunExperiment(const ExperimentConfig& config, const std::string& out_dir,
                               const RunOptions& options = {});

}  // namespace spanbench::loop
