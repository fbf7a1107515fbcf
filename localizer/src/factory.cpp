// MakeLocalizer: a method from its typed config, or by name from YAML
// (configs/localizer/<method>.yaml) through the typed one; DefaultConfig.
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
};

struct Name {
    std::string operator()(const CsmLocalizerConfig&) const { return "csm"; }
    std::string operator()(const ImuCsmLocalizerConfig&) const { return "imu_csm"; }
    std::string operator()(const NdtLocalizerConfig&) const { return "ndt"; }
    std::string operator()(const GicpLocalizerConfig&) const { return "gicp"; }
    std::string operator()(const SecantLocalizerConfig&) const { return "secant"; }
    std::string operator()(const SecantPlusLocalizerConfig&) const { return "secant_plus"; }
};

}  // namespace

std::vector<std::string> LocalizerNames() {
    return {"csm", "imu_csm", "ndt", "gicp", "secant", "secant_plus"};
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
    throw UnknownMethodError(name, "<defaults>");
}

std::string MethodName(const MethodConfig& config) { return std::visit(Name{}, config); }

std::unique_ptr<Localizer> MakeLocalizer(const MethodConfig& config, const PriorMap& map,
                                         const LocalizerInit& init) {
    return std::visit(Factory{map, init}, config);
}

std::unique_ptr<Localizer> MakeLocalizer(const std::string& name, const YAML::Node& config,
                                         const std::string& config_file, const PriorMap& map,
                                         const LocalizerInit& init) {
    config::Reader r(config, config_file);
    return MakeLocalizer(LoadMethodConfig(name, r), map, init);
}

std::unique_ptr<Localizer> MakeLocalizerFromFile(const std::string& name,
                                                 const std::string& config_file,
                                                 const PriorMap& map, const LocalizerInit& init) {
    config::Reader r = config::Reader::FromFile(config_file);
    return MakeLocalizer(name, r.node(), config_file, map, init);
}

}  // namespace spanbench::localizer
