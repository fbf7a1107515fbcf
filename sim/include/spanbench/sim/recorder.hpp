// A simulated flight streamed frame by frame (SimulatedFlight), written to a directory when
// asked (FlightWriter, docs/design.md "Data on disk"); RecordFlight = both, for `spanbench fly`.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/sim/conditions.hpp"
#include "spanbench/sim/conductor_sway.hpp"
#include "spanbench/sim/flight.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/sim/imu.hpp"
#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::sim {

/// What to fly: sensor, IMU and flight (its `faults` and `seed` are the ones used).
struct FlightSetup {
    LidarConfig lidar;
    ImuConfig imu;
    FlightConfig flight;
    int max_frames = -1;    ///< -1: every complete scan of the flight
    std::string world_dir;  ///< reference kept in the record and meta.yaml
    /// IMU/clock/mounting errors and the conductors' weather (default: ideal, as before).
    FlightConditions conditions;
};

struct RecordResult {
    int frames = 0;
    std::vector<int> lost_frames;
    std::int64_t firings = 0, rays = 0, points = 0;
    double raycast_s = 0.0;  ///< wall time inside the lidar simulation
    double wall_s = 0.0;     ///< whole recording, including file output
    double rays_per_s() const { return raycast_s > 0 ? rays / raycast_s : 0.0; }
    double firings_per_s() const { return raycast_s > 0 ? firings / raycast_s : 0.0; }
};

/// The simulator as a FrameSource: ground truth and IMU of the whole flight are made up front
/// (cheap), scans a batch at a time (one parallel loop) as Next() asks for them. The world must
/// outlive it; the flight flies it under setup.conditions.weather (world()). The record keeps
/// the nominal T_body_imu; IMU samples carry the device's stamps, ground truth the true times.
/// Throws std::invalid_argument when the world cannot host the flight.
class SimulatedFlight : public FrameSource {
  public:
    SimulatedFlight(const worlds::World& world, const FlightSetup& setup);
    ~SimulatedFlight() override;

    const FlightRecord& record() const override { return record_; }
    /// The same with the poses as computed, before the TUM text's rounding: what a recording
    /// writes (formatting a read-back pose again can move a quaternion's 12th decimal).
    const FlightRecord& exact_record() const { return exact_; }
    RecordedFrame Next() override;
    int next_index() const override { return next_; }
    /// Counts of the frames simulated so far (raycast time, rays, lost frames).
    const RecordResult& stats() const { return stats_; }
    const FlightSetup& setup() const { return setup_; }
    /// The world flown: the given one, or the one derived under the conditions' weather.
    const worlds::World& world() const;
    /// The conductors' sway about world()'s wires (null when they hang still): frame f's scan
    /// sees wire i turned about its chord by sway()->Swing(ScanStart(f) + T/2)[i].
    const ConductorSway* sway() const;

  private:
    struct Impl;
    FlightSetup setup_;
    std::unique_ptr<Impl> impl_;
    FlightRecord record_, exact_;
    std::deque<RecordedFrame> batch_;
    RecordResult stats_;
    int next_ = 0;
};

/// Writes a recording: scans as they come, then groundtruth.tum, trajectory.tum, imu.csv,
/// timing.yaml (wall-clock figures) and, last, meta.yaml with complete: true — all into a hidden
/// sibling of `out_dir` that Finish() renames into place. Destroyed unfinished, it leaves an
/// earlier recording in `out_dir` untouched. Throws io::DataError when `out_dir` exists and is
/// not a recording (or empty).
class FlightWriter {
  public:
    explicit FlightWriter(const std::string& out_dir);
    ~FlightWriter();
    void Write(const RecordedFrame& frame);
    /// `threads` is recorded in timing.yaml (the caller owns tbb::global_control). With
    /// swaying conductors (`sway`) also conductor_sway.csv: each scan's middle time and every
    /// wire's turn about its chord from the flown world's blow-out [rad], as the scan saw it.
    void Finish(const worlds::World& world, const FlightSetup& setup, const FlightRecord& record,
                const RecordResult& result, int threads, const ConductorSway* sway = nullptr);

  private:
    std::unique_ptr<io::StagedDir> stage_;
    std::string dir_;
};

/// A SimulatedFlight whose frames are also written to a recording as they pass.
class RecordingTee : public FrameSource {
  public:
    RecordingTee(SimulatedFlight& flight, const std::string& out_dir)
        : flight_(flight), writer_(out_dir) {}
    const FlightRecord& record() const override { return flight_.record(); }
    int next_index() const override { return flight_.next_index(); }
    RecordedFrame Next() override;
    /// Writes the rest of the recording (meta.yaml last); throws std::logic_error unless every
    /// frame has passed.
    RecordResult Finish(const worlds::World& world, int threads);

  private:
    SimulatedFlight& flight_;
    FlightWriter writer_;
};

struct RecordOptions {
    std::string out_dir;
    FlightSetup setup;
    int threads = 0;  ///< recorded in meta.yaml (the caller owns tbb::global_control)
    std::function<void(int done, int total)> progress;
};

/// Simulates the whole flight into `options.out_dir`.
RecordResult RecordFlight(const worlds::World& world, const RecordOptions& options);

}  // namespace spanbench::sim
