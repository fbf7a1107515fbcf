// What the ROS 1 bag and the ROS 2 (MCAP) recordings share, free of ROS types: a flight's times
// (doubles, as their "%.9f" text gives them) as exact nanoseconds and back, an epoch as decimal
// text, and groundtruth.tum's numbers as written.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "spanbench/common/data_error.hpp"

namespace spanbench::sim::recording_text {

inline constexpr std::int64_t kNsPerS = 1000000000;

/// Time `t` [s] in whole nanoseconds, through its "%.9f" text so it is exact. Throws
/// io::DataError (naming `where`) when |t| >= `range_s`, the `stamp` kind's range ("ROS").
inline std::int64_t ExactNs(double t, double range_s, const char* stamp, const std::string& where) {
    if (!(std::abs(t) < range_s)) {
        throw io::DataError(
            where, 0, "time " + std::to_string(t) + " s is outside a " + stamp + " stamp's range");
    }
    char text[64];
    std::snprintf(text, sizeof(text), "%.9f", std::abs(t));
    const char* dot = std::strchr(text, '.');
    const std::int64_t ns =
        std::strtoll(text, nullptr, 10) * kNsPerS + std::strtoll(dot + 1, nullptr, 10);
    return t < 0.0 ? -ns : ns;
}

/// The inverse: the double nearest to "sec.nsec" of ns − epoch (what strtod of the TUM or CSV
/// text gives).
inline double FlightTime(std::int64_t ns, std::int64_t epoch_ns) {
    const std::int64_t d = ns - epoch_ns;
    const std::uint64_t a = d < 0 ? std::uint64_t(-d) : std::uint64_t(d);
    char text[64];
    std::snprintf(text, sizeof(text), "%s%llu.%09llu", d < 0 ? "-" : "",
                  static_cast<unsigned long long>(a / kNsPerS),
                  static_cast<unsigned long long>(a % kNsPerS));
    return std::strtod(text, nullptr);
}

/// An epoch as the meta topic's decimal seconds ("1700000000.000000000").
inline std::string FormatEpoch(std::int64_t epoch_ns) {
    char text[48];
    std::snprintf(text, sizeof(text), "%lld.%09lld", static_cast<long long>(epoch_ns / kNsPerS),
                  static_cast<long long>(epoch_ns % kNsPerS));
    return text;
}

/// groundtruth.tum as the numbers its text holds (t x y z qx qy qz qw): a reader rebuilds the
/// poses from these exactly as io::ParseTumLine does, so they come back bit for bit.
inline std::vector<std::array<double, 8>> RawTumRows(const std::string& path) {
    std::istringstream in(io::ReadFileBytes(path, std::uintmax_t(1) << 30));
    std::vector<std::array<double, 8>> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
        std::istringstream ss(line);
        std::array<double, 8> row{};
        for (double& v : row) ss >> v;
        if (!ss) throw io::DataError(path, 0, "unreadable pose line '" + line + "'");
        rows.push_back(row);
    }
    return rows;
}

}  // namespace spanbench::sim::recording_text
