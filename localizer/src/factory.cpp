// MakeLocalizer: a method from its typed config, or by name from YAML
// (configs/localizer/<method>.yaml) through the typed one; DefaultConfig.
#include <cmath>
#include <sstream>

#include "methods.hpp"
#include "spanbench/localizer/config_yaml.hpp"

namespace spanbench::localizer {
namespace {

// One factory per alternative of MethodConfig.
struct Factory {
    const PriorMap& map;
    const LocalizerInit& init;
    auto operator()(const CsmLocalizerConfig& c) const { return MakeCsmLocalizer(c, init); }
    auto operator()(const ImuCsmLocalizerConfig& c) const { return MakeImuCsmLocalizer(c, init); }
    auto operator()(const NdtLocalizerConfig& c) const { return MakeNdtLocalizer(c, map, init); }
    auto operator()(const GicpLocalizerConfig& c) const { return MakeGicpLocalizer(c, map, init); }
    auto operator()(const SecantLocalizerConfig& c) const {
        return MakeSecantLocalizer(c, map, init);
    }
    auto operator()(const SecantPlusLocalizerConfig& c) const {
        return MakeSecantPlusLocalizer(c, map, init);
    }
    auto operator()(const LioLocalizerConfig& c) const { return MakeLioLocalizer(c, map, init); }
};

struct Name {
    std::string operator()(const CsmLocalizerConfig&) const { return "csm"; }
    std::string operator()(const ImuCsmLocalizerConfig&) const { return "imu_csm"; }
    std::string operator()(const NdtLocalizerConfig&) const { return "ndt"; }
    std::string operator()(const GicpLocalizerConfig&) const { return "gicp"; }
    std::string operator()(const SecantLocalizerConfig&) const { return "secant"; }
    std::string operator()(const SecantPlusLocalizerConfig&) const { return "secant_plus"; }
    std::string operator()(const LioLocalizerConfig&) const { return "lio"; }
};

}  // namespace

std::vector<std::string> LocalizerNames() {
    return {"csm", "imu_csm", "ndt", "gicp", "secant", "secant_plus", "lio"};
}

config::ConfigError UnknownMethodError(const std::string& name, const std::string& file) {
    std::string known;
    for (const auto& n : LocalizerNames()) known += (known.empty() ? "" : ", ") + n;
    return config::ConfigError(file, 0, "method",
                               "unknown method '" + name + "' (known: " + known + ")");
}

MethodConfig DefaultConfig(const std::string& name) {
    if (name == "csm") return CsmLocalizerConfig{};
    if (name == "imu_csm") return ImuCsmLocalizerConfig{};
    if (name == "ndt") return NdtLocalizerConfig{};
    if (name == "gicp") return GicpLocalizerConfig{};
    if (name == "secant") return SecantLocalizerConfig{};
    if (name == "secant_plus") return SecantPlusLocalizerConfig{};
    if (name == "lio") return LioLocalizerConfig{};
    throw UnknownMethodError(name, "<defaults>");
}

std::string MethodName(const MethodConfig& config) { return std::visit(Name{}, config); }

std::unique_ptr<Localizer> MakeLocalizer(const MethodConfig& config, const PriorMap& map,
                                         const LocalizerInit& init) {
    return std::visit(Factory{map, init}, config);
}

namespace {

// PCL's NDT voxel grid indexes its cells with 32-bit integers: a resolution at which the map's
// bounding box needs 2^31 cells or more leaves the grid "not searchable" and every frame
// silently unaligned. Refused here with the smallest resolution that fits this map.
void CheckNdtResolution(const MethodConfig& method, const PriorMap& map, config::Reader& r) {
    const auto* ndt = std::get_if<NdtLocalizerConfig>(&method);
    if (!ndt || (map.towers.empty() && map.wires.empty())) return;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const Eigen::Vector3f& p : map.towers) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (const WireModel& w : map.wires) {
        for (const Eigen::Vector3f& p : {w.end_a, w.end_b})
            lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d box = (hi - lo).cast<double>();
    const double res = ndt->ndt.resolution_m;
    double cells = 1.0;
    for (int k = 0; k < 3; ++k) cells *= std::floor(box[k] / res) + 1.0;
    if (cells < 2147483647.0) return;
    const double need = std::cbrt(box.x() * box.y() * std::max(box.z(), 1.0) / 2147483647.0);
    std::ostringstream msg;
    msg << "out of range for this map: its " << box.x() << " x " << box.y() << " x " << box.z()
        << " m box needs " << cells
        << " NDT cells, more than PCL's 2^31; use >= " << std::ceil(need * 1.05 * 100.0) / 100.0
        << " m";
    config::Reader ndt_reader = r.Child("ndt");
    ndt_reader.Fail("resolution_m", msg.str());
}

}  // namespace

std::unique_ptr<Localizer> MakeLocalizer(const std::string& name, const YAML::Node& config,
                                         const std::string& config_file, const PriorMap& map,
                                         const LocalizerInit& init) {
    config::Reader r(config, config_file);
    const MethodConfig method = LoadMethodConfig(name, r);
    CheckNdtResolution(method, map, r);
    return MakeLocalizer(method, map, init);
}

std::unique_ptr<Localizer> MakeLocalizerFromFile(const std::string& name,
                                                 const std::string& config_file,
                                                 const PriorMap& map, const LocalizerInit& init) {
    config::Reader r = config::Reader::FromFile(config_file);
    return MakeLocalizer(name, r.node(), config_file, map, init);
}

}  // namespace spanbench::localizer
