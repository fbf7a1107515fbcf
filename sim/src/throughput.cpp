// Raw Embree against the full simulator, side by side on the rays of one flight.
#include "spanbench/sim/throughput.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "spanbench/sim/lidar.hpp"

namespace spanbench::sim {

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
double BestOf(int repeats, F&& f) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

// Casts every ray; returns the number of hits (so the work cannot be optimised away).
std::int64_t CastRaw(const WorldScene& scene, const std::vector<WorldRay>& rays) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, rays.size(), 1024), std::int64_t{0},
        [&](const tbb::blocked_range<std::size_t>& r, std::int64_t hits) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const WorldRay& w = rays[i];
                RTCRayHit rh;
                rh.ray.org_x = w.org[0], rh.ray.org_y = w.org[1], rh.ray.org_z = w.org[2];
                rh.ray.dir_x = w.dir[0], rh.ray.dir_y = w.dir[1], rh.ray.dir_z = w.dir[2];
                rh.ray.tnear = 0.0f, rh.ray.tfar = w.tfar, rh.ray.time = 0.0f;
                rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene.scene(), &context, &rh);
                hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            }
            return hits;
        },
        [](std::int64_t a, std::int64_t b) { return a + b; });
}

}  // namespace

ThroughputReport MeasureThroughput(const worlds::World& world, const FlightConfig& flight,
                                   const LidarConfig& lidar, const ThroughputConfig& c) {
    const WorldScene scene(world);
    const FlightTrajectory trajectory(world, flight);
    const int available = static_cast<int>(trajectory.duration_s() / lidar.scan_period_s());
    const int first = std::clamp(c.first_frame, 0, std::max(0, available - c.frames));
    const int frames = std::min(c.frames, available - first);
    LidarConfig single = lidar, wide = lidar;
    single.beam_mode = BeamMode::kSingle;
    wide.beam_mode = BeamMode::kDivergence;
    const LidarSimulator sim_single(scene, single, {}, 1), sim_wide(scene, wide, {}, 1);

    std::vector<WorldRay> rays;
    for (int f = first; f < first + frames; ++f) {
        const std::vector<WorldRay> r = sim_single.CollectRays(trajectory, f);
        rays.insert(rays.end(), r.begin(), r.end());
    }
    ThroughputReport out;
    out.frames = frames;
    out.rays = static_cast<std::int64_t>(rays.size());
    out.subrays = static_cast<int>(BeamFootprint(wide).size());
    std::int64_t hits = 0;
    const double t_raw = BestOf(c.repeats, [&] { hits = CastRaw(scene, rays); });
    std::int64_t pts_single = 0, pts_wide = 0, rays_wide = 0, firings = 0;
    const double t_single = BestOf(c.repeats, [&] {
        pts_single = firings = 0;
        for (int f = first; f < first + frames; ++f) {
            const Scan s = sim_single.Simulate(trajectory, f);
            pts_single += s.stats.points, firings += s.stats.firings;
        }
    });
    const double t_wide = BestOf(c.repeats, [&] {
        pts_wide = rays_wide = 0;
        for (int f = first; f < first + frames; ++f) {
            const Scan s = sim_wide.Simulate(trajectory, f);
            pts_wide += s.stats.points, rays_wide += s.stats.rays;
        }
    });
    out.hit_fraction = rays.empty() ? 0.0 : static_cast<double>(hits) / rays.size();
    out.raw_embree_rays_per_s = out.rays / t_raw;
    out.sim_single_rays_per_s = firings / t_single;
    out.sim_single_firings_per_s = firings / t_single;
    out.sim_divergence_rays_per_s = rays_wide / t_wide;
    out.sim_divergence_firings_per_s = firings / t_wide;
    out.points_per_s_single = pts_single / t_single;
    out.points_per_s_divergence = pts_wide / t_wide;
    out.points_per_scan_single = frames > 0 ? static_cast<double>(pts_single) / frames : 0.0;
    out.points_per_scan_divergence = frames > 0 ? static_cast<double>(pts_wide) / frames : 0.0;
    out.realtime_factor_single = out.sim_single_firings_per_s / lidar.firings_per_s();
    out.realtime_factor_divergence = out.sim_divergence_firings_per_s / lidar.firings_per_s();
    return out;
}

}  // namespace spanbench::sim
