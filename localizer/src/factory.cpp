// MakeLocalizer: a method by name from its YAML config (configs/localizer/<method>.yaml).
#include "csm_localizer.hpp"
#include "scan_to_map.hpp"

namespace spanbench::localizer {

const char* StatusName(Status status) {
    switch (status) {
        case Status::kOk:
            return "ok";
        case Status::kDegraded:
            return "degraded";
        case Status::kLost:
            return "lost";
    }
    return "?";
}

std::vector<std::string> LocalizerNames() { return {"csm", "imu_csm", "ndt", "gicp", "secant"}; }

std::unique_ptr<Localizer> MakeLocalizer(const std::string& name, const YAML::Node& config,
                                         const std::string& config_file, const PriorMap& map,
                                         const LocalizerInit& init) {
    config::Reader r(config, config_file);
    if (name == "csm" || name == "imu_csm") {
        return MakeCsmLocalizer(LoadCsmLocalizerConfig(r, name == "imu_csm"), init);
    }
    if (name == "secant") return MakeCsmLocalizer(LoadSecantLocalizerConfig(r), init, &map);
    if (name == "ndt" || name == "gicp") {
        return MakeScanToMapLocalizer(LoadScanToMapConfig(r, name), map, init);
    }
    std::string known;
    for (const auto& n : LocalizerNames()) known += (known.empty() ? "" : ", ") + n;
    throw config::ConfigError(config_file, 0, "method",
                              "unknown method '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Localizer> MakeLocalizerFromFile(const std::string& name,
                                                 const std::string& config_file,
                                                 const PriorMap& map, const LocalizerInit& init) {
    config::Reader r = config::Reader::FromFile(config_file);
    return MakeLocalizer(name, r.node(), config_file, map, init);
}

}  // namespace spanbench::localizer
