// YAML nodes of numbers for the emitted files (meta.yaml, configs as used), through the one
// number writer (spanbench/common/yaml_number.hpp): exact and as short as it reads back.
#pragma once

#include <yaml-cpp/yaml.h>

#include <vector>

#include "spanbench/common/yaml_number.hpp"

namespace spanbench::sim {

inline YAML::Node Num(double v) { return YAML::Node(yaml::ExactNumber(v)); }

inline YAML::Node NumList(const std::vector<double>& values) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (double v : values) list.push_back(Num(v));
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
}

}  // namespace spanbench::sim
