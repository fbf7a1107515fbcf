// Frames in memory and frames from disk are the same frames: a flight streamed from the
// simulator and its recording read back give identical records, scans and localizer estimates;
// the one scan-in-world function puts noise-free returns on the world's surfaces.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/loop/localize.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench {
namespace {

namespace fs = std::filesystem;
std::string Src(const std::string& rel) { return std::string(SPANBENCH_SOURCE_DIR) + "/" + rel; }

worlds::World SmallWorld() {
    worlds::WorldRecipe recipe;
    recipe.towers = 2;
    recipe.terrain.margin_m = 60.0;
    worlds::ResolveClassDefaults(recipe);
    return worlds::GenerateWorld(recipe);
}

sim::FlightSetup ShortFlight() {
    sim::FlightSetup s;
    s.lidar = sim::LoadLidarConfigFile(Src("configs/sensors/vlp16_single.yaml"));
    s.imu = sim::LoadImuConfigFile(Src("configs/imus/adis16448.yaml"));
    s.flight = sim::LoadFlightConfigFile(Src("configs/flights/inspect.yaml"));
    s.flight.faults.dropout_rate = 0.05;
    s.flight.faults.missing_fraction = 0.2;
    s.max_frames = 12;
    return s;
}

bool SamePose(const io::StampedPose& a, const io::StampedPose& b) {
    return a.t == b.t && a.T.matrix() == b.T.matrix();
}

TEST(FlightSource, StreamedFlightEqualsItsRecordingReadBack) {
    const worlds::World world = SmallWorld();
    const fs::path dir =
        fs::temp_directory_path() / ("spanbench_stream_" + std::to_string(getpid()));
    fs::remove_all(dir);
    sim::RecordOptions o;
    o.out_dir = (dir / "flight").string();
    o.setup = ShortFlight();
    sim::RecordFlight(world, o);
    sim::FlightReader disk(o.out_dir);
    sim::SimulatedFlight live(world, o.setup);

    const sim::FlightRecord& a = live.record();
    const sim::FlightRecord& b = disk.record();
    ASSERT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.scan_period_s, b.scan_period_s);
    EXPECT_EQ(a.T_body_lidar.matrix(), b.T_body_lidar.matrix());
    EXPECT_EQ(a.T_body_imu.matrix(), b.T_body_imu.matrix());
    ASSERT_EQ(a.groundtruth.size(), b.groundtruth.size());
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    ASSERT_EQ(a.imu.size(), b.imu.size());
    for (std::size_t i = 0; i < a.groundtruth.size(); ++i) {
        EXPECT_TRUE(SamePose(a.groundtruth[i], b.groundtruth[i])) << i;
    }
    for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
        ASSERT_TRUE(SamePose(a.trajectory[i], b.trajectory[i])) << i;
    }
    for (std::size_t i = 0; i < a.imu.size(); ++i) {
        ASSERT_EQ(a.imu[i].t, b.imu[i].t);
        ASSERT_EQ(a.imu[i].gyro, b.imu[i].gyro);
        ASSERT_EQ(a.imu[i].accel, b.imu[i].accel);
    }
    sim::FrameList frames(live);
    for (int k = 0; k < a.frames; ++k) {
        const sim::RecordedFrame x = frames.frames()[k], y = disk.Next();
        ASSERT_EQ(x.index, y.index);
        ASSERT_EQ(x.t_start, y.t_start);
        ASSERT_EQ(x.points.size(), y.points.size()) << k;
        for (std::size_t i = 0; i < x.points.size(); ++i) {
            const sim::ScanPoint &p = x.points[i], &q = y.points[i];
            ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z && p.intensity == q.intensity &&
                        p.ring == q.ring && p.time == q.time && p.label == q.label)
                << "frame " << k << " point " << i;
        }
    }

    // The same estimates, bit for bit, from memory and from disk.
    localizer::PriorMap map;  // imu_csm needs none; csm neither
    std::vector<loop::MethodSpec> methods = {{"imu_csm", Src("configs/localizer/imu_csm.yaml")},
                                             {"csm", Src("configs/localizer/csm.yaml")}};
    frames.Rewind();
    sim::FlightReader disk2(o.out_dir);
    const auto from_memory = loop::Localize(frames, methods, map);
    const auto from_disk = loop::Localize(disk2, methods, map);
    for (std::size_t m = 0; m < methods.size(); ++m) {
        ASSERT_EQ(from_memory[m].estimate.size(), static_cast<std::size_t>(a.frames));
        for (int k = 0; k < a.frames; ++k) {
            EXPECT_TRUE(SamePose(from_memory[m].estimate[k], from_disk[m].estimate[k]))
                << methods[m].name << " frame " << k;
        }
    }
    fs::remove_all(dir);
}

TEST(FlightSource, MissingMethodConfigIsBadInput) {
    const worlds::World world = SmallWorld();
    sim::FlightSetup s = ShortFlight();
    s.max_frames = 2;
    sim::SimulatedFlight flight(world, s);
    const localizer::PriorMap map;
    EXPECT_THROW(loop::Localize(flight, {{"csm", "/nonexistent/csm.yaml"}}, map), loop::InputError);
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Brute force over every face with that label.
double DistanceToMesh(const worlds::Mesh& mesh, worlds::Label label, const Eigen::Vector3d& p) {
    double best = 1e300;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        if (mesh.labels[f] != label) continue;
        const Eigen::Vector3i& t = mesh.triangles[f];
        const Eigen::Vector3d q = ClosestOnTriangle(p, mesh.vertices[t[0]].cast<double>(),
                                                    mesh.vertices[t[1]].cast<double>(),
                                                    mesh.vertices[t[2]].cast<double>());
        best = std::min(best, (q - p).norm());
    }
    return best;
}

// Noise-free single rays: every conductor return placed by ScanInWorld lies on its tube (the
// catenary's distance minus the conductor radius is ~0); every tower return on a tower face
// (brute-force distance to the mesh as the oracle).
TEST(ScanInWorld, NoiseFreeReturnsLieOnTheWorld) {
    const worlds::World world = SmallWorld();
    sim::FlightSetup s = ShortFlight();
    s.lidar.range_noise_sigma_m = 0.0;
    s.lidar.range_quantum_m = 0.0;
    s.flight.faults = {};
    s.max_frames = 4;
    sim::SimulatedFlight flight(world, s);
    double worst_wire = 0.0, worst_tower = 0.0;
    int wires = 0, towers = 0;
    for (int k = 0; k < flight.frame_count(); ++k) {
        const sim::RecordedFrame f = flight.Next();
        const std::vector<Eigen::Vector3d> w = sim::ScanInWorld(f, flight.record().trajectory);
        ASSERT_EQ(w.size(), f.points.size());
        for (std::size_t i = 0; i < w.size(); ++i) {
            const auto label = static_cast<worlds::Label>(f.points[i].label);
            if (label == worlds::Label::kConductor) {
                double nearest = 1e300;
                for (const worlds::Wire& wire : world.wires) {
                    nearest = std::min(nearest, wire.curve.Distance(w[i]) - 0.5 * wire.diameter_m);
                }
                worst_wire = std::max(worst_wire, std::abs(nearest));
                ++wires;
            } else if (label == worlds::Label::kTower && towers < 400 && i % 7 == 0) {
                worst_tower = std::max(worst_tower, DistanceToMesh(world.mesh, label, w[i]));
                ++towers;
            }
        }
    }
    ASSERT_GT(wires, 20);
    ASSERT_GT(towers, 50);
    std::printf(
        "%d conductor returns within %.4f m of their tube, %d tower returns within %.4f m "
        "of a tower face\n",
        wires, worst_wire, towers, worst_tower);
    EXPECT_LT(worst_wire, 0.01);
    EXPECT_LT(worst_tower, 0.01);
}

}  // namespace
}  // namespace spanbench
