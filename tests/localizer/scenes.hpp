// Synthetic scenes built in code for the localizer tests: a ground patch, lattice-like towers
// (boxes of points) and sagging wires, all from seeded keyed random streams.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "spanbench/worlds/random.hpp"

namespace spanbench::test {

/// Points on the surface of an axis-aligned box.
inline void AddBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n, random::Stream& rng,
                   std::vector<Eigen::Vector3d>* out) {
    for (int i = 0; i < n; ++i) {
        Eigen::Vector3d p(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()),
                          rng.Uniform(lo.z(), hi.z()));
        const int face = static_cast<int>(rng.Uniform() * 6.0) % 6;
        p[face / 2] = face % 2 ? hi[face / 2] : lo[face / 2];
        out->push_back(p);
    }
}

/// A random scene around the origin: ground at z = -20, a few boxes ("towers") and poles.
inline std::vector<Eigen::Vector3d> RandomScene(std::uint64_t seed, int points_per_object = 300) {
    random::Stream rng(random::Key(seed, 1));
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d c(rng.Uniform(-30, 30), rng.Uniform(-30, 30), -20.0);
        const Eigen::Vector3d half(rng.Uniform(1, 4), rng.Uniform(1, 4), 0.0);
        AddBox(c - half, c + half + Eigen::Vector3d(0, 0, rng.Uniform(15, 35)), points_per_object,
               rng, &pts);
    }
    for (int i = 0; i < 400; ++i) {
        pts.emplace_back(rng.Uniform(-40, 40), rng.Uniform(-40, 40), -20.0 + 0.05 * rng.Normal());
    }
    return pts;
}

/// p_sensor = T_map_sensor^-1 p_map, with Gaussian noise.
inline std::vector<Eigen::Vector3f> ToSensor(const std::vector<Eigen::Vector3d>& map_pts,
                                             const Eigen::Isometry3d& T_map_sensor, double sigma,
                                             std::uint64_t seed) {
    std::vector<Eigen::Vector3f> out;
    const Eigen::Isometry3d inv = T_map_sensor.inverse();
    for (std::size_t i = 0; i < map_pts.size(); ++i) {
        random::Stream rng(random::Key(seed, 2, i));
        const Eigen::Vector3d n(rng.Normal(), rng.Normal(), rng.Normal());
        out.push_back((inv * (map_pts[i] + sigma * n)).cast<float>());
    }
    return out;
}

inline std::vector<Eigen::Vector3f> ToFloat(const std::vector<Eigen::Vector3d>& pts) {
    std::vector<Eigen::Vector3f> out;
    for (const auto& p : pts) out.push_back(p.cast<float>());
    return out;
}

inline Eigen::Isometry3d Pose(double x, double y, double z, double yaw_deg, double roll_deg = 0,
                              double pitch_deg = 0) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    return T;
}

inline void ExpectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double rot_deg,
                           double trans_m) {
    EXPECT_LE((a.translation() - b.translation()).norm(), trans_m)
        << "a = " << a.translation().transpose() << ", b = " << b.translation().transpose();
    const double angle = Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
    EXPECT_LE(angle * 180 / M_PI, rot_deg);
}

}  // namespace spanbench::test
