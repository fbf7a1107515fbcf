// The one number writer of every YAML file spanbench writes (world.yaml, map.yaml, meta.yaml,
// configs as used): the shortest "%.Ng" text, N >= 6, that reads back as exactly the same value.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace spanbench::yaml {

inline std::string ExactNumber(double x) {
    char buf[64];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof(buf), "%.*g", precision, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    return buf;
}

inline std::string ExactNumber(float x) {
    char buf[64];
    for (int precision = 6; precision <= 9; ++precision) {
        std::snprintf(buf, sizeof(buf), "%.*g", precision, static_cast<double>(x));
        if (std::strtof(buf, nullptr) == x) break;
    }
    return buf;
}

}  // namespace spanbench::yaml
