#include "spanbench/loop/map.hpp"

#include <filesystem>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/json.hpp"
#include "spanbench/worlds/random.hpp"

namespace spanbench::loop {
namespace {

// A per-frame pose error keyed by (seed, frame): the stand-in for SLAM map error, in the
// sensor's frame (T_world_lidar * noise), so a rotation error turns the scan about the sensor.
Eigen::Isometry3d MapNoise(std::uint64_t seed, int frame, double sigma_m, double sigma_deg) {
    random::Stream rng(random::Key(seed, 0x4D4150, frame));
    Eigen::Vector3d t(rng.Normal(), rng.Normal(), rng.Normal());
    Eigen::Vector3d r(rng.Normal(), rng.Normal(), rng.Normal());
    r *= sigma_deg * M_PI / 180.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (r.norm() > 0) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    T.translation() = sigma_m * t;
    return T;
}

bool IsWireLabel(std::uint16_t label) {
    const auto l = static_cast<worlds::Label>(label);
    return l == worlds::Label::kConductor || l == worlds::Label::kShieldWire;
}

}  // namespace

std::pair<double, double> ChainageRange(const worlds::World& world,
                                        const std::vector<io::StampedPose>& poses) {
    std::pair<double, double> range{0.0, 0.0};
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const double c = world.Chainage(poses[i].T.translation().head<2>());
        range.first = i ? std::min(range.first, c) : c;
        range.second = i ? std::max(range.second, c) : c;
    }
    return range;
}

MapResult BuildMap(sim::FrameSource& mapping, const worlds::World* world, const MapOptions& o) {
    int frames = mapping.frame_count();
    if (o.max_frames >= 0) frames = std::min(frames, o.max_frames);
    // Aggregate: each point with the ground-truth pose at its own time (de-skewed), then the
    // frame's map noise. Labels are kept only to score the separation.
    std::vector<Eigen::Vector3f> points;
    std::vector<std::uint8_t> truth;
    for (int k = 0; k < frames; ++k) {
        const sim::RecordedFrame f = mapping.Next();
        // The frame's pose error moves its points as T * E * T^-1 (T at the scan start).
        const Eigen::Isometry3d T = io::InterpolatePose(mapping.record().trajectory, f.t_start);
        const Eigen::Isometry3d noise =
            T * MapNoise(o.seed, k, o.noise_m, o.noise_deg) * T.inverse();
        const std::vector<Eigen::Vector3d> in_world =
            sim::ScanInWorld(f, mapping.record().trajectory);
        for (std::size_t i = 0; i < in_world.size(); ++i) {
            points.push_back((noise * in_world[i]).cast<float>());
            truth.push_back(IsWireLabel(f.points[i].label));
        }
        if (o.progress) o.progress(k + 1, frames);
    }
    const localizer::MapBuildResult r = localizer::BuildPriorMap(points, o.build);
    MapResult out;
    out.map = r.map;
    MapStats& s = out.stats;
    s.points = points.size();
    s.frames = frames;
    s.wires = r.map.wires.size();
    for (const auto& w : r.map.wires)
        s.bytes_per_wire_max = std::max(s.bytes_per_wire_max, w.bytes());
    s.raw_wire_cloud_bytes = r.raw_wire_bytes;
    s.wire_points = r.wire_points;
    for (auto t : truth) s.true_wire_points += t;
    s.tower_points = r.map.towers.size();
    s.wire_cloud_points = r.map.wire_points.size();
    s.content = r.map.content;
    s.tower_boxes = r.map.tower_boxes.size();
    s.rejected_fragments = r.rejected_fragments;
    s.separation = localizer::ScoreSeparation(r.is_wire, truth);
    if (world != nullptr) {
        s.reconstruction = CompareWithWorld(r, points, *world);
        const auto& gt = mapping.record().groundtruth;
        s.chainage_m = ChainageRange(*world, {gt.begin(), gt.begin() + frames});
    }
    s.noise_m = o.noise_m;
    s.noise_deg = o.noise_deg;
    s.seed = o.seed;
    return out;
}

std::string MapStatsJson(const MapStats& s) {
    const WireTruthReport& t = s.reconstruction;
    JsonWriter j;
    j.BeginObject().Key("schema").String("spanbench.map_stats/1");
    j.Key("points").Integer(s.points).Key("frames").Integer(s.frames);
    j.Break().Key("wires").Integer(s.wires).Key("bytes_per_wire_max").Integer(s.bytes_per_wire_max);
    j.Key("raw_wire_cloud_bytes").Integer(s.raw_wire_cloud_bytes);
    j.Break().Key("wire_points").Integer(s.wire_points);
    j.Key("true_wire_points").Integer(s.true_wire_points);
    j.Key("tower_points").Integer(s.tower_points);
    j.Key("wire_cloud_points").Integer(s.wire_cloud_points);
    j.Break().Key("content").String(localizer::MapContentName(s.content));
    j.Key("tower_boxes").Integer(s.tower_boxes);
    j.Key("rejected_fragments").Integer(s.rejected_fragments);
    j.Break().Key("separation").BeginObject();
    j.Key("precision").Number(s.separation.precision);
    j.Key("recall").Number(s.separation.recall).EndObject();
    j.Break().Key("reconstruction").BeginObject();
    j.Key("matched_wires").Integer(t.matched);
    j.Key("matched_shield_wires").Integer(t.matched_shield);
    j.Key("unmatched_wires").Integer(t.unmatched);
    j.Key("fit_error_max_m").Number(t.fit_error_max_m);
    j.Key("error_vs_truth_mean_m").Number(t.error_mean_m);
    j.Key("error_vs_truth_max_m").Number(t.error_max_m);
    j.Key("bridged_sections").Integer(t.bridged_sections);
    j.Key("bridged_length_m").Number(t.bridged_length_m);
    j.Key("bridged_error_mean_m").Number(t.bridged_error_mean_m);
    j.Key("bridged_error_max_m").Number(t.bridged_error_max_m).EndObject();
    j.Break().Key("chainage_m").BeginArray().Number(s.chainage_m.first, 8);
    j.Number(s.chainage_m.second, 8).EndArray();
    j.Break().Key("map_noise").BeginObject();
    j.Key("sigma_m").Number(s.noise_m).Key("sigma_deg").Number(s.noise_deg);
    j.Key("seed").Integer(static_cast<std::int64_t>(s.seed)).EndObject();
    j.EndObject();
    return j.str();
}

void SaveMapResult(const MapResult& result, const std::string& dir) {
    std::filesystem::create_directories(dir);
    localizer::SaveMap(result.map, dir);
    io::WriteTextAtomically(dir + "/map_stats.json", MapStatsJson(result.stats));
}

}  // namespace spanbench::loop
