// One factory per method, each in the method's own source file; MakeLocalizer dispatches on
// the MethodConfig's alternative (factory.cpp).
#pragma once

#include <memory>
#include <string>

#include "spanbench/localizer/config.hpp"
#include "spanbench/localizer/localizer.hpp"

namespace spanbench::localizer {

/// The error for a method name not in LocalizerNames() (factory.cpp).
config::ConfigError UnknownMethodError(const std::string& name, const std::string& file);

std::unique_ptr<Localizer> MakeCsmLocalizer(const CsmLocalizerConfig& config,
                                            const LocalizerInit& init);  // csm_localizer.cpp
std::unique_ptr<Localizer> MakeImuCsmLocalizer(const ImuCsmLocalizerConfig& config,
                                               const LocalizerInit& init);  // csm_localizer.cpp
std::unique_ptr<Localizer> MakeSecantLocalizer(const SecantLocalizerConfig& config,
                                               const PriorMap& map,
                                               const LocalizerInit& init);  // secant_localizer.cpp
std::unique_ptr<Localizer> MakeSecantPlusLocalizer(
    const SecantPlusLocalizerConfig& config, const PriorMap& map,
    const LocalizerInit& init);  // secant_plus_localizer.cpp
std::unique_ptr<Localizer> MakeLioLocalizer(const LioLocalizerConfig& config, const PriorMap& map,
                                            const LocalizerInit& init);  // lio_localizer.cpp
std::unique_ptr<Localizer> MakeNdtLocalizer(const NdtLocalizerConfig& config, const PriorMap& map,
                                            const LocalizerInit& init);  // scan_to_map.cpp
std::unique_ptr<Localizer> MakeGicpLocalizer(const GicpLocalizerConfig& config, const PriorMap& map,
                                             const LocalizerInit& init);  // scan_to_map.cpp

}  // namespace spanbench::localizer
