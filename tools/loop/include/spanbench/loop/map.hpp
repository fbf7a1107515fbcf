// The prior map from a mapping flight: the scans placed in the world with the ground truth at
// each point's time plus a per-frame pose noise (standing in for the paper's SLAM-built map),
// the map built (Sec. III), and scored against the world (wire/tower separation, wires against
// the exact catenaries). The localizer never sees the ground truth; this side scores it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/sim/flight.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::loop {

enum class MapNoiseModel {
    kSurvey,  ///< a post-processed GNSS/INS survey trajectory (below) + per-frame noise
    kIid,     ///< independent per-frame noise only (averages away over many frames)
};
const char* MapNoiseModelName(MapNoiseModel model);
bool ParseMapNoiseModel(const std::string& name, MapNoiseModel* model);

/// The mapping poses' error. The survey model's defaults are a post-processed (PPK) GNSS/INS
/// of the UAV class, after the Applanix APX-15 UAV data sheet's post-processed figures
/// (position 0.02-0.05 m, roll and pitch 0.025 deg, heading 0.08 deg): first-order Gauss-Markov
/// errors (correlated over minutes, as PPK residuals are), a fixed LiDAR boresight error and a
/// fixed lever-arm error, drawn once per map; the per-frame noise comes on top.
struct MapNoise {
    MapNoiseModel model = MapNoiseModel::kSurvey;
    double frame_sigma_m = 0.02;    ///< per-frame translation noise σ (both models)
    double frame_sigma_deg = 0.05;  ///< per-frame rotation noise σ (both models)
    double horizontal_sigma_m = 0.03, vertical_sigma_m = 0.05;      ///< Gauss-Markov position σ
    double roll_pitch_sigma_deg = 0.025, heading_sigma_deg = 0.08;  ///< Gauss-Markov attitude σ
    double correlation_s = 120.0;       ///< Gauss-Markov correlation time
    double boresight_sigma_deg = 0.02;  ///< fixed LiDAR-to-INS rotation error, per axis
    double lever_arm_sigma_m = 0.01;    ///< fixed LiDAR-to-INS translation error, per axis
};

/// Reads a `map_survey:` block (the survey model's σ and correlation time) into `noise`.
void LoadSurveyNoise(config::Reader reader, MapNoise* noise);

/// The map error of each mapping frame (frame k at time t_k, in order), as a world-frame
/// transform of the frame's points: N = P(e_pos) · R_o(e_att) · T (B · E_k) T⁻¹, with T the
/// sensor pose, e_pos / e_att the Gauss-Markov position and attitude errors (R_o turns about
/// the sensor), B the fixed boresight / lever arm and E_k the per-frame noise.
class MapNoiseProcess {
  public:
    MapNoiseProcess(const MapNoise& noise, std::uint64_t seed);
    Eigen::Isometry3d Next(double t, const Eigen::Isometry3d& T_world_sensor);

  private:
    MapNoise noise_;
    std::uint64_t seed_;
    int frame_ = 0;
    double t_ = 0.0;
    Eigen::Matrix<double, 6, 1> gm_ = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Isometry3d boresight_ = Eigen::Isometry3d::Identity();
};

struct MapOptions {
    localizer::MapBuildConfig build;
    MapNoise noise;
    std::uint64_t seed = 1;  ///< of the pose noise
    int max_frames = -1;     ///< frames of the mapping flight used (-1: all)
    std::function<void(int done, int total)> progress;
};

/// Reconstructed wires against the world's exact catenaries.
struct WireTruthReport {
    int matched = 0;               ///< reconstructed wires matched to a true wire
    int matched_shield = 0;        ///< of them, shield wires
    int unmatched = 0;             ///< fragments: reconstructed wires no true wire explains
    double fit_error_max_m = 0.0;  ///< largest stored fit error S
    double error_mean_m = 0.0, error_max_m = 0.0;  ///< curve vs truth over the fitted range
    int bridged_sections = 0;  ///< stretches >= 5 m of the fitted range without wire points
    double bridged_length_m = 0.0;
    double bridged_error_mean_m = 0.0, bridged_error_max_m = 0.0;
};

/// map_stats.json.
struct MapStats {
    std::size_t points = 0;
    int frames = 0;
    std::size_t wires = 0;
    int bytes_per_wire_max = 0;
    std::size_t raw_wire_cloud_bytes = 0;
    std::size_t wire_points = 0, true_wire_points = 0, tower_points = 0;
    std::size_t wire_cloud_points = 0;  ///< the stored raw wire cloud (`full` only), voxelized
    localizer::MapContent content = localizer::MapContent::kFull;
    std::size_t tower_boxes = 0;
    int rejected_fragments = 0;  ///< fitted clusters that do not hang tower to tower
    localizer::SeparationScore separation;
    /// The separation's false positives by their true label (what the builder took for wire).
    std::map<std::string, std::size_t> false_positive_labels;
    WireTruthReport reconstruction;  ///< all zero without a world
    MapNoise noise;
    std::uint64_t seed = 0;
    /// The corridor stretch the mapping flight covered (chainage of its ground truth) [m].
    std::pair<double, double> chainage_m{0.0, 0.0};
};

struct MapResult {
    localizer::PriorMap map;
    MapStats stats;
};

/// Consumes the frames of `mapping` (up to options.max_frames). `world` (may be null) scores
/// the reconstruction.
MapResult BuildMap(sim::FrameSource& mapping, const worlds::World* world,
                   const MapOptions& options);
/// The same pass made into one map per content (options.build.content is ignored): each
/// equals BuildMap's with that content, the frames aggregated and the wires found once.
std::vector<MapResult> BuildMaps(sim::FrameSource& mapping, const worlds::World* world,
                                 const MapOptions& options,
                                 const std::vector<localizer::MapContent>& contents);

/// The mapping flight over a world it was not planned for (a sampled world): it flies
/// kSampledSurveyLeadM further at both ends, cleared of the ground and the crowns
/// (sim::ClearFlight; throws std::invalid_argument where it cannot be).
sim::FlightConfig SampledWorldSurvey(sim::FlightConfig mapping, const worlds::World& world);
/// A survey flies on past the stretch it maps: a sampled inspection pass (another side, offset
/// and speed, an angle tower at the end) must not leave the mapped chainage. Beyond the 9 m a
/// drawn pass was measured to overrun a 30 m lead (a far side at the last, angle tower) [m].
constexpr double kSampledSurveyLeadM = 50.0;

/// The stretch of the corridor a flight covers: the chainage range of its poses [m].
std::pair<double, double> ChainageRange(const worlds::World& world,
                                        const std::vector<io::StampedPose>& poses);

/// map.yaml, towers.pcd and map_stats.json into `dir`.
void SaveMapResult(const MapResult& result, const std::string& dir);
std::string MapStatsJson(const MapStats& stats);

WireTruthReport CompareWithWorld(const localizer::MapBuildResult& map,
                                 const std::vector<Eigen::Vector3f>& points,
                                 const worlds::World& world);

}  // namespace spanbench::loop
