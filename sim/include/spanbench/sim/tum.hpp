// TUM trajectory files ("t tx ty tz qx qy qz qw" per line), readable by evo.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "spanbench/common/atomic_file.hpp"

namespace spanbench::io {

struct StampedPose {
    double t = 0.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
};

inline std::string FormatTumLine(const StampedPose& p) {
    const Eigen::Quaterniond q(p.T.rotation());
    const Eigen::Vector3d x = p.T.translation();
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%.9f %.9f %.9f %.9f %.12f %.12f %.12f %.12f\n", p.t, x.x(),
                  x.y(), x.z(), q.x(), q.y(), q.z(), q.w());
    return buf;
}

inline void WriteTum(const std::string& path, const std::vector<StampedPose>& poses) {
    WriteAtomically(path, [&](std::ostream& out) {
        for (const auto& p : poses) out << FormatTumLine(p);
    });
}

/// One "t tx ty tz qx qy qz qw" line; nullopt unless it starts with 8 numbers.
inline std::optional<StampedPose> ParseTumLine(const std::string& line) {
    std::istringstream ss(line);
    double v[8];
    for (double& x : v) {
        if (!(ss >> x)) return std::nullopt;
    }
    StampedPose p;
    p.t = v[0];
    p.T.setIdentity();
    p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    p.T.linear() = Eigen::Quaterniond(v[7], v[4], v[5], v[6]).normalized().toRotationMatrix();
    return p;
}

/// Throws std::runtime_error("path:line: ...") on a malformed line; '#' starts a comment.
inline std::vector<StampedPose> ReadTum(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::vector<StampedPose> out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        std::optional<StampedPose> p = ParseTumLine(line);
        if (!p) {
            throw std::runtime_error(path + ":" + std::to_string(n) +
                                     ": expected 8 numbers 't tx ty tz qx qy qz qw'");
        }
        out.push_back(*p);
    }
    return out;
}

/// The pose at time t from stamped poses sorted by time: lerp/slerp between the neighbours,
/// clamped to the first and last pose. Throws std::invalid_argument when `poses` is empty.
inline Eigen::Isometry3d InterpolatePose(const std::vector<StampedPose>& poses, double t) {
    if (poses.empty()) throw std::invalid_argument("InterpolatePose: no poses");
    auto before = [](const StampedPose& p, double x) { return p.t < x; };
    const auto hi = std::lower_bound(poses.begin(), poses.end(), t, before);
    if (hi == poses.begin()) return poses.front().T;
    if (hi == poses.end()) return poses.back().T;
    const auto lo = std::prev(hi);
    const double span = hi->t - lo->t;
    const double f = span > 0.0 ? (t - lo->t) / span : 0.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = (1.0 - f) * lo->T.translation() + f * hi->T.translation();
    T.linear() = Eigen::Quaterniond(lo->T.linear())
                     .slerp(f, Eigen::Quaterniond(hi->T.linear()))
                     .toRotationMatrix();
    return T;
}

}  // namespace spanbench::io
