// Running localizers over a flight frame by frame: every method sees the same frames in memory
// as they come from the FrameSource (simulated live or read back from a recording).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/localizer.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/tum.hpp"

namespace spanbench::loop {

/// Makes a localizer that is not built in (one written in Python: tools/python) over the prior
/// map from the known start; `map` outlives the localizer.
using LocalizerFactory = std::function<std::unique_ptr<localizer::Localizer>(
    const localizer::PriorMap& map, const localizer::LocalizerInit& init)>;

/// One method: made by `factory` when given, else from its typed config when given, else from
/// the YAML file that configures it (configs/localizer/<name>.yaml; a missing file is bad
/// input, never a fall-back to defaults).
struct MethodSpec {
    std::string name;
    std::string config_file;
    std::optional<localizer::MethodConfig> config;
    LocalizerFactory factory;
};

struct FrameLog {
    int frame = 0;
    double t = 0.0;
    double wall_ms = 0.0;
    localizer::Status status = localizer::Status::kOk;
    double score = 0.0;
    int iterations = 0;
    bool has_covariance = false;
    Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();  ///< map frame [m²]
};

/// One method's run over a flight: its estimate (T_map_lidar at each scan start, as the method
/// returned it) and per-frame log.
struct MethodRun {
    std::string name;
    std::vector<io::StampedPose> estimate;
    std::vector<FrameLog> log;
    int lost_frames = 0;
    int degraded_frames = 0;
};

/// The estimate as estimate_<name>.tum stores it: what evo reads back is what gets scored.
std::vector<io::StampedPose> StoredEstimate(const MethodRun& run);

/// A localizer fed frame by frame.
class MethodRunner {
  public:
    /// Throws loop::InputError when the config file is missing, config::ConfigError when it is
    /// bad. `map` must outlive the runner.
    MethodRunner(const MethodSpec& spec, const localizer::PriorMap& map,
                 const sim::FlightRecord& flight);
    void Process(const sim::RecordedFrame& frame);
    const MethodRun& run() const { return run_; }

  private:
    const sim::FlightRecord& flight_;
    std::unique_ptr<localizer::Localizer> localizer_;
    MethodRun run_;
};

/// Runs every method over the first `max_frames` frames (-1: all) of `flight`, frame by frame.
std::vector<MethodRun> Localize(sim::FrameSource& flight, const std::vector<MethodSpec>& methods,
                                const localizer::PriorMap& map, int max_frames = -1,
                                const std::function<void(int done, int total)>& progress = {});

/// Frame times of a run: mean, nearest-rank p95 (the smallest value with at least 95 % of the
/// frames at or below), max.
struct FrameTiming {
    double mean = 0.0, p95 = 0.0, max = 0.0;
};
FrameTiming TimingOf(std::vector<double> frame_ms);

/// timing.csv (method,frame,t,wall_ms,status,score,iterations): the rows of `runs`, after the
/// rows of other methods kept from `previous_csv` (the text of an earlier timing.csv, or "").
std::string TimingCsv(const std::vector<MethodRun>& runs, const std::string& previous_csv = "");

}  // namespace spanbench::loop
