// The common interface of every localization method and the factories that make one: from a
// typed config (config.hpp) or by name from YAML.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/prior_map.hpp"
#include "spanbench/localizer/types.hpp"

namespace spanbench::localizer {

class Localizer {
  public:
    virtual ~Localizer() = default;

    /// Estimates T_map_lidar at `frame.t_start`. `since_last` holds the IMU samples received
    /// since the previous call, up to the end of this frame (empty when there is no IMU).
    /// Never throws on an empty or feature-less frame: it returns kLost/kDegraded instead.
    virtual FrameResult process(const LidarFrame& frame,
                                const std::vector<ImuSample>& since_last) = 0;

    virtual std::string name() const = 0;
};

/// Names accepted by MakeLocalizer and DefaultConfig.
std::vector<std::string> LocalizerNames();

/// Makes the method `config` holds, no YAML involved (start from DefaultConfig(name)). The
/// values are used as given: range checks are the YAML loaders'. `map` must outlive the
/// localizer.
std::unique_ptr<Localizer> MakeLocalizer(const MethodConfig& config, const PriorMap& map,
                                         const LocalizerInit& init);

/// Makes method `name` ("csm", "imu_csm", "ndt", "gicp", "secant") from its YAML config, which
/// overrides DefaultConfig(name) (null node: all defaults). `config_file` names the source in error
/// messages. Throws config::ConfigError on an unknown method or a bad config. `map` must outlive
/// the localizer.
std::unique_ptr<Localizer> MakeLocalizer(const std::string& name, const YAML::Node& config,
                                         const std::string& config_file, const PriorMap& map,
                                         const LocalizerInit& init);

/// The same, reading the config from a file.
std::unique_ptr<Localizer> MakeLocalizerFromFile(const std::string& name,
                                                 const std::string& config_file,
                                                 const PriorMap& map, const LocalizerInit& init);

}  // namespace spanbench::localizer
