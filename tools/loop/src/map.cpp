#include "spanbench/loop/map.hpp"

#include <filesystem>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/loop/json.hpp"
#include "spanbench/sim/flight_sampler.hpp"
#include "spanbench/worlds/random.hpp"

namespace spanbench::loop {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d SmallRotation(const Eigen::Vector3d& r) {
    return r.norm() > 0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix()
                        : Eigen::Matrix3d::Identity();
}

// A pose error with independent normal translation (σ_m per axis) and rotation (σ_deg).
Eigen::Isometry3d RandomPose(random::Stream& rng, double sigma_m, double sigma_deg) {
    Eigen::Vector3d t(rng.Normal(), rng.Normal(), rng.Normal());
    Eigen::Vector3d r(rng.Normal(), rng.Normal(), rng.Normal());
    r *= sigma_deg * M_PI / 180.0;  // as the per-frame model always computed it
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = SmallRotation(r);
    T.translation() = sigma_m * t;
    return T;
}

bool IsWireLabel(std::uint16_t label) {
    const auto l = static_cast<worlds::Label>(label);
    return l == worlds::Label::kConductor || l == worlds::Label::kShieldWire;
}

}  // namespace

const char* MapNoiseModelName(MapNoiseModel model) {
    return model == MapNoiseModel::kSurvey ? "survey" : "iid";
}

bool ParseMapNoiseModel(const std::string& name, MapNoiseModel* model) {
    if (name == "survey")
        *model = MapNoiseModel::kSurvey;
    else if (name == "iid")
        *model = MapNoiseModel::kIid;
    else
        return false;
    return true;
}

void LoadSurveyNoise(config::Reader r, MapNoise* n) {
    auto sigma = [&r](const char* key, double* field, double hi) {
        r.Optional(key, field);
        r.Check(*field >= 0.0 && *field <= hi, key, "in [0, " + std::to_string(int(hi)) + "]");
    };
    sigma("horizontal_sigma_m", &n->horizontal_sigma_m, 10.0);
    sigma("vertical_sigma_m", &n->vertical_sigma_m, 10.0);
    sigma("roll_pitch_sigma_deg", &n->roll_pitch_sigma_deg, 10.0);
    sigma("heading_sigma_deg", &n->heading_sigma_deg, 10.0);
    sigma("boresight_sigma_deg", &n->boresight_sigma_deg, 10.0);
    sigma("lever_arm_sigma_m", &n->lever_arm_sigma_m, 10.0);
    r.Optional("correlation_s", &n->correlation_s);
    r.Check(n->correlation_s > 0.0 && n->correlation_s <= 1e6, "correlation_s", "in (0, 1e6]");
    r.Finish();
}

MapNoiseProcess::MapNoiseProcess(const MapNoise& noise, std::uint64_t seed)
    : noise_(noise), seed_(seed) {
    if (noise_.model == MapNoiseModel::kSurvey) {
        random::Stream rng(random::Key(seed_, 0x424F5245));  // the map's fixed mounting error
        boresight_ = RandomPose(rng, noise_.lever_arm_sigma_m, noise_.boresight_sigma_deg);
    }
}

Eigen::Isometry3d MapNoiseProcess::Next(double t, const Eigen::Isometry3d& T) {
    const int k = frame_++;
    random::Stream frame_rng(random::Key(seed_, 0x4D4150, k));
    Eigen::Isometry3d E =
        boresight_ * RandomPose(frame_rng, noise_.frame_sigma_m, noise_.frame_sigma_deg);
    Eigen::Isometry3d N = T * E * T.inverse();
    if (noise_.model == MapNoiseModel::kIid) return N;
    // First-order Gauss-Markov, stationary from the first frame: e_k = φ e_k-1 + σ√(1-φ²) w.
    const double sigma[6] = {noise_.horizontal_sigma_m,
                             noise_.horizontal_sigma_m,
                             noise_.vertical_sigma_m,
                             noise_.roll_pitch_sigma_deg * kDeg,
                             noise_.roll_pitch_sigma_deg * kDeg,
                             noise_.heading_sigma_deg * kDeg};
    const double phi = k == 0 ? 0.0 : std::exp(-std::max(0.0, t - t_) / noise_.correlation_s);
    t_ = t;
    random::Stream rng(random::Key(seed_, 0x47415553, k));
    for (int i = 0; i < 6; ++i) {
        gm_[i] = phi * gm_[i] + sigma[i] * std::sqrt(1.0 - phi * phi) * rng.Normal();
    }
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.translation() = gm_.head<3>();
    Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
    R.linear() = SmallRotation(gm_.tail<3>());
    const Eigen::Translation3d to(T.translation()), back(-T.translation());
    return P * to * R * back * N;
}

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
    return std::move(BuildMaps(mapping, world, o, {o.build.content}).front());
}

std::vector<MapResult> BuildMaps(sim::FrameSource& mapping, const worlds::World* world,
                                 const MapOptions& o,
                                 const std::vector<localizer::MapContent>& contents) {
    int frames = mapping.frame_count();
    if (o.max_frames >= 0) frames = std::min(frames, o.max_frames);
    // Aggregate: each point with the ground-truth pose at its own time (de-skewed), then the
    // frame's map noise. Labels are kept only to score the separation.
    std::vector<Eigen::Vector3f> points;
    std::vector<std::uint8_t> truth;
    std::vector<std::uint16_t> labels;
    MapNoiseProcess error(o.noise, o.seed);
    for (int k = 0; k < frames; ++k) {
        const sim::RecordedFrame f = mapping.Next();
        // The frame's pose error moves its points (T at the scan start).
        const Eigen::Isometry3d T = io::InterpolatePose(mapping.record().trajectory, f.t_start);
        const Eigen::Isometry3d noise = error.Next(f.t_start, T);
        const std::vector<Eigen::Vector3d> in_world =
            sim::ScanInWorld(f, mapping.record().trajectory);
        for (std::size_t i = 0; i < in_world.size(); ++i) {
            points.push_back((noise * in_world[i]).cast<float>());
            truth.push_back(IsWireLabel(f.points[i].label));
            labels.push_back(f.points[i].label);
        }
        if (o.progress) o.progress(k + 1, frames);
    }
    const std::vector<localizer::MapBuildResult> built =
        localizer::BuildPriorMaps(points, o.build, contents);
    std::vector<MapResult> maps;
    for (const localizer::MapBuildResult& r : built) {
        MapResult& out = maps.emplace_back();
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
        for (std::size_t i = 0; i < labels.size(); ++i) {
            if (r.is_wire[i] && !truth[i])
                ++s.false_positive_labels[worlds::LabelName(worlds::Label(labels[i]))];
        }
        if (world != nullptr) {
            s.reconstruction = CompareWithWorld(r, points, *world);
            const auto& gt = mapping.record().groundtruth;
            s.chainage_m = ChainageRange(*world, {gt.begin(), gt.begin() + frames});
        }
        s.noise = o.noise;
        s.seed = o.seed;
    }
    return maps;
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
    j.Key("recall").Number(s.separation.recall);
    j.Key("false_positive_labels").BeginObject();
    for (const auto& [label, n] : s.false_positive_labels) j.Key(label).Integer(n);
    j.EndObject().EndObject();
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
    const MapNoise& n = s.noise;
    j.Key("model").String(MapNoiseModelName(n.model));
    j.Key("sigma_m").Number(n.frame_sigma_m).Key("sigma_deg").Number(n.frame_sigma_deg);
    if (n.model == MapNoiseModel::kSurvey) {
        j.Key("horizontal_sigma_m").Number(n.horizontal_sigma_m);
        j.Key("vertical_sigma_m").Number(n.vertical_sigma_m);
        j.Key("roll_pitch_sigma_deg").Number(n.roll_pitch_sigma_deg);
        j.Key("heading_sigma_deg").Number(n.heading_sigma_deg);
        j.Key("correlation_s").Number(n.correlation_s);
        j.Key("boresight_sigma_deg").Number(n.boresight_sigma_deg);
        j.Key("lever_arm_sigma_m").Number(n.lever_arm_sigma_m);
    }
    j.Key("seed").Integer(static_cast<std::int64_t>(s.seed)).EndObject();
    j.EndObject();
    return j.str();
}

sim::FlightConfig SampledWorldSurvey(sim::FlightConfig mapping, const worlds::World& world) {
    mapping.lead_m += kSampledSurveyLeadM;
    return sim::ClearFlight(mapping, world);
}

void SaveMapResult(const MapResult& result, const std::string& dir) {
    std::filesystem::create_directories(dir);
    localizer::SaveMap(result.map, dir);
    io::WriteTextAtomically(dir + "/map_stats.json", MapStatsJson(result.stats));
}

}  // namespace spanbench::loop
