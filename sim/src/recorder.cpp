// Recording a flight: scans, ground truth, IMU, then meta.yaml last.
#include "spanbench/sim/recorder.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/tum.hpp"
#include "spanbench/sim/lidar.hpp"
#include "spanbench/sim/recording.hpp"
#include "yaml_number.hpp"

namespace spanbench::sim {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

YAML::Node MetaYaml(const worlds::World& world, const RecordOptions& o, const RecordResult& r,
                    double scan_period) {
    YAML::Node m;
    m["schema"] = "spanbench.flight/1";
    m["software_version"] = "0.1.0";
    m["world"]["dir"] = std::filesystem::absolute(o.world_dir).lexically_normal().string();
    m["world"]["name"] = world.recipe.name;
    m["world"]["seed"] = world.recipe.seed;
    m["seed"] = o.flight.seed;
    m["frames"] = r.frames;
    m["scan_period_s"] = Num(scan_period);
    YAML::Node lost(YAML::NodeType::Sequence);
    for (int f : r.lost_frames) lost.push_back(f);
    lost.SetStyle(YAML::EmitterStyle::Flow);
    m["lost_frames"] = lost;
    m["trajectory_frame"] = "lidar";  // both TUM files hold T_world_lidar
    YAML::Node sim;
    sim["frames"] = r.frames;
    sim["firings"] = r.firings;
    sim["rays"] = r.rays;
    sim["points"] = r.points;
    sim["raycast_s"] = Num(r.raycast_s);
    sim["rays_per_s"] = Num(r.rays_per_s());
    sim["firings_per_s"] = Num(r.firings_per_s());
    sim["realtime_factor"] = Num(r.firings_per_s() / o.lidar.firings_per_s());
    sim["threads"] = o.threads;
    sim["wall_s"] = Num(r.wall_s);
    m["sim"] = sim;
    m["sensor"] = LidarConfigToYaml(o.lidar);
    m["imu"] = ImuConfigToYaml(o.imu);
    m["flight"] = FlightConfigToYaml(o.flight);
    m["complete"] = true;
    return m;
}

}  // namespace

RecordResult RecordFlight(const worlds::World& world, const RecordOptions& o) {
    const auto t0 = Clock::now();
    namespace fs = std::filesystem;
    fs::create_directories(fs::path(o.out_dir) / "scans");
    fs::remove(fs::path(o.out_dir) / "meta.yaml");  // the old recording is no longer valid
    for (const auto& e : fs::directory_iterator(fs::path(o.out_dir) / "scans")) {
        if (e.path().extension() == ".pcd") fs::remove(e.path());  // no stale scans left over
    }

    const std::uint64_t seed = o.flight.seed;
    const std::vector<WireGap> gaps = ResolveWireGaps(o.flight.faults, world, seed);
    const WorldScene scene(world, gaps);
    const FlightTrajectory trajectory(world, o.flight);
    const LidarSimulator lidar(scene, o.lidar, o.flight.faults, seed);
    const double T = o.lidar.scan_period_s();
    int frames = static_cast<int>(std::floor(trajectory.duration_s() / T + 1e-9));
    if (o.max_frames >= 0) frames = std::min(frames, o.max_frames);

    RecordResult r;
    r.frames = frames;
    std::vector<io::StampedPose> groundtruth;
    constexpr int kBatch = 8;  // frames per parallel loop: keeps both cores busy to the end
    for (int f0 = 0; f0 < frames; f0 += kBatch) {
        const auto ts = Clock::now();
        const std::vector<Scan> scans =
            lidar.Simulate(trajectory, f0, std::min(kBatch, frames - f0));
        r.raycast_s += Seconds(ts, Clock::now());
        for (const Scan& scan : scans) {
            r.firings += scan.stats.firings;
            r.rays += scan.stats.rays;
            r.points += scan.stats.points;
            if (scan.lost) r.lost_frames.push_back(scan.frame);
            WritePcd(ScanPath(o.out_dir, scan.frame), scan.points);
            groundtruth.push_back({scan.t_start, trajectory.Motion(scan.t_start).T_world_body *
                                                     o.lidar.T_body_lidar});
            if (o.progress) o.progress(scan.frame + 1, frames);
        }
    }
    const double end_s = frames * T;
    const std::vector<ImuRecord> imu = SimulateImu(trajectory, o.imu, seed, end_s);
    std::vector<io::StampedPose> dense;
    dense.reserve(imu.size());
    for (const ImuRecord& s : imu) {
        dense.push_back({s.t, trajectory.Motion(s.t).T_world_body * o.lidar.T_body_lidar});
    }
    io::WriteTum((fs::path(o.out_dir) / "groundtruth.tum").string(), groundtruth);
    io::WriteTum((fs::path(o.out_dir) / "trajectory.tum").string(), dense);
    WriteImuCsv((fs::path(o.out_dir) / "imu.csv").string(), imu);
    r.wall_s = Seconds(t0, Clock::now());
    YAML::Emitter out;
    out << MetaYaml(world, o, r, T);
    io::WriteTextAtomically((fs::path(o.out_dir) / "meta.yaml").string(),
                            std::string(out.c_str()) + "\n");
    return r;
}

}  // namespace spanbench::sim
