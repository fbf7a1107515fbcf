// TUM trajectory files ("t tx ty tz qx qy qz qw" per line), readable by evo.
#pragma once

#include <Eigen/Geometry>
#include <cstdio>
#include <fstream>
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
        std::istringstream ss(line);
        double v[8];
        for (double& x : v) {
            if (!(ss >> x)) {
                throw std::runtime_error(path + ":" + std::to_string(n) +
                                         ": expected 8 numbers 't tx ty tz qx qy qz qw'");
            }
        }
        StampedPose p;
        p.t = v[0];
        p.T.setIdentity();
        p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
        p.T.linear() = Eigen::Quaterniond(v[7], v[4], v[5], v[6]).normalized().toRotationMatrix();
        out.push_back(p);
    }
    return out;
}

}  // namespace spanbench::io
