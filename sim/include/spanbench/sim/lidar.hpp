// The spinning lidar: every firing is cast from the sensor pose at its own time (motion
// distortion), points are returned in the sensor frame at that time with their time offset.
#pragma once

#include <cstdint>
#include <vector>

#include "spanbench/sim/embree_scene.hpp"
#include "spanbench/sim/faults.hpp"
#include "spanbench/sim/lidar_config.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/returns.hpp"
#include "spanbench/sim/trajectory.hpp"

namespace spanbench::sim {

struct ScanStats {
    std::int64_t firings = 0;
    std::int64_t rays = 0;  ///< Embree rays cast (firings × sub-rays)
    std::int64_t points = 0;
};

struct Scan {
    int frame = 0;
    double t_start = 0.0;
    bool lost = false;  ///< whole-frame loss fault: no points
    std::vector<ScanPoint> points;
    ScanStats stats;
};

/// A world-space ray as Embree takes it (the raw-throughput bench casts these).
struct WorldRay {
    float org[3];
    float dir[3];
    float tfar;
};

class LidarSimulator {
  public:
    /// The scene must outlive the simulator.
    LidarSimulator(const WorldScene& scene, const LidarConfig& lidar, const FaultConfig& faults,
                   std::uint64_t seed);

    /// The scan starting at t_start = frame · scan period: sequences fire every 55.296 µs of
    /// absolute time, so the azimuth grid drifts from scan to scan as on the real sensor.
    /// Parallel over firings (tbb::parallel_for); identical output on any thread count.
    Scan Simulate(const Trajectory& trajectory, int frame) const;
    /// The central-beam world rays of that scan, in firing order.
    std::vector<WorldRay> CollectRays(const Trajectory& trajectory, int frame) const;

    const LidarConfig& config() const { return lidar_; }
    double ScanStart(int frame) const { return frame * lidar_.scan_period_s(); }

  private:
    struct Laser {
        double cos_el, sin_el, offset_z, daz, cos_daz, sin_daz;
        std::uint16_t ring;
    };
    struct SequencePose;
    SequencePose PoseAt(const Trajectory& trajectory, double t) const;
    void SequenceRange(int frame, std::int64_t* first, std::int64_t* end) const;
    /// Single-ray mode: the firings of one sequence cast as one 16-wide packet.
    void SingleRaySequence(const SequencePose& P, double ca, double sa, std::int64_t sequence,
                           int frame, double t_offset, RTCIntersectContext* context,
                           std::vector<SubHit>& hits, std::vector<ScanPoint>& out) const;
    /// Returns of one firing → noisy, quantised, fault-filtered points in the sensor frame.
    void EmitPoints(std::vector<SubHit>& hits, const Eigen::Vector3d& d_s,
                    const Eigen::Vector3d& o_s, const Laser& laser, int frame, std::uint64_t ray,
                    float time, std::vector<ScanPoint>& out) const;

    const WorldScene& scene_;
    LidarConfig lidar_;
    FaultConfig faults_;
    std::uint64_t seed_;
    std::vector<Laser> lasers_;
    std::vector<SubRay> footprint_;
};

}  // namespace spanbench::sim
