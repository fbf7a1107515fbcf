// Numbers for emitted YAML with 12 significant digits: a yaml-cpp Node stores a double with 17
// ("0.029999999999999999"), which is exact but hard to read in meta.yaml.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <string>
#include <vector>

namespace spanbench::sim {

inline YAML::Node Num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.12g", v);
    return YAML::Node(std::string(buf));
}

inline YAML::Node NumList(const std::vector<double>& values) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (double v : values) list.push_back(Num(v));
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
}

}  // namespace spanbench::sim
