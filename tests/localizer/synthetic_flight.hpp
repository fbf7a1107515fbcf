// A synthetic LiDAR + IMU flight made in code for the localizer tests and `spanbench bench
// localizer` when no recorded flight is given: a turning, rolling UAV among box "towers" and
// poles over flat ground; scans are motion-distorted like a spinning sensor's.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "spanbench/worlds/random.hpp"
#include "spanbench/localizer/types.hpp"

namespace spanbench::synthetic {

struct FlightConfig {
    int frames = 40;
    double rate_hz = 10.0;
    double speed_mps = 5.0;
    double turn_rate_rps = 0.05;
    double roll_amplitude_rad = 0.03;
    double altitude_m = 8.0;
    double max_range_m = 50.0;
    double range_noise_m = 0.02;
    double imu_rate_hz = 200.0;
    std::uint64_t seed = 1;
};

struct Flight {
    std::vector<localizer::LidarFrame> frames;
    std::vector<localizer::ImuSample> imu;
    std::vector<Eigen::Isometry3d> groundtruth;  ///< T_world_lidar at each frame start
    std::vector<Eigen::Vector3f> world_points;   ///< the scene, for a prior map
    /// IMU samples with t in (t0, t1].
    std::vector<localizer::ImuSample> ImuBetween(double t0, double t1) const {
        std::vector<localizer::ImuSample> out;
        for (const auto& s : imu)
            if (s.t > t0 && s.t <= t1) out.push_back(s);
        return out;
    }
};

inline Eigen::Isometry3d PoseAt(const FlightConfig& c, double t) {
    const double w = c.turn_rate_rps, v = c.speed_mps, yaw = w * t;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(v / w * std::sin(w * t), v / w * (1.0 - std::cos(w * t)),
                                      c.altitude_m + 0.3 * std::sin(0.7 * t));
    T.linear() =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(0.5 * c.roll_amplitude_rad * std::sin(1.3 * t),
                           Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(c.roll_amplitude_rad * std::sin(2.0 * t), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    return T;
}

inline std::vector<Eigen::Vector3d> Scene(std::uint64_t seed) {
    random::Stream rng(random::Key(seed, 101));
    std::vector<Eigen::Vector3d> pts;
    for (double x = -40; x <= 120; x += 1.0)
        for (double y = -60; y <= 80; y += 1.0) pts.emplace_back(x, y, 0.02 * rng.Normal());
    const auto box = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double spacing) {
        for (double x = lo.x(); x <= hi.x(); x += spacing)
            for (double y = lo.y(); y <= hi.y(); y += spacing)
                for (double z = lo.z(); z <= hi.z(); z += spacing) {
                    const bool face = x == lo.x() || x + spacing > hi.x() || y == lo.y() ||
                                      y + spacing > hi.y() || z + spacing > hi.z();
                    if (face) pts.emplace_back(x, y, z);
                }
    };
    for (int i = 0; i < 24; ++i) {  // towers along and beside the path
        const double x = -20 + 6.0 * i + rng.Uniform(-2, 2);
        const double side = (i % 2 ? 1 : -1) * rng.Uniform(12, 25);
        const double y = 0.01 * x * x * 0.25 + side;
        const double half = rng.Uniform(1.5, 3.5);
        box({x - half, y - half, 0}, {x + half, y + half, rng.Uniform(10, 30)}, 0.5);
    }
    return pts;
}

inline Flight MakeFlight(const FlightConfig& c) {
    Flight f;
    const std::vector<Eigen::Vector3d> scene = Scene(c.seed);
    for (const auto& p : scene) f.world_points.push_back(p.cast<float>());
    const double period = 1.0 / c.rate_hz;
    for (int k = 0; k < c.frames; ++k) {
        const double t0 = k * period;
        const Eigen::Isometry3d T0 = PoseAt(c, t0);
        f.groundtruth.push_back(T0);
        localizer::LidarFrame frame;
        frame.t_start = t0;
        const Eigen::Isometry3d inv0 = T0.inverse();
        for (std::size_t i = 0; i < scene.size(); ++i) {
            const Eigen::Vector3d q0 = inv0 * scene[i];
            const double r = q0.norm();
            if (r < 1.0 || r > c.max_range_m || std::abs(q0.z()) > r * std::sin(15 * M_PI / 180))
                continue;
            // Azimuth decides when the spinning beam sees the point (one turn per frame).
            double az = std::atan2(q0.y(), q0.x());
            if (az < 0) az += 2 * M_PI;
            const double tau = az / (2 * M_PI) * period;
            random::Stream rng(random::Key(c.seed, k, i));
            const Eigen::Vector3d q = PoseAt(c, t0 + tau).inverse() * scene[i];
            localizer::LidarPoint p;
            p.p = (q * (1.0 + c.range_noise_m * rng.Normal() / q.norm())).cast<float>();
            p.time_s = float(tau);
            frame.points.push_back(p);
        }
        f.frames.push_back(std::move(frame));
    }
    // IMU: body rates and specific force by finite differences of the true trajectory.
    const double dt = 1.0 / c.imu_rate_hz, h = 1e-3;
    for (double t = 0.0; t <= c.frames * period + 0.2; t += dt) {
        const Eigen::Isometry3d T = PoseAt(c, t);
        localizer::ImuSample s;
        s.t = t;
        const Eigen::AngleAxisd d(T.rotation().transpose() * PoseAt(c, t + h).rotation());
        s.gyro = d.angle() * d.axis() / h;
        const Eigen::Vector3d acc = (PoseAt(c, t + h).translation() - 2 * T.translation() +
                                     PoseAt(c, t - h).translation()) /
                                    (h * h);
        s.accel = T.rotation().transpose() * (acc + Eigen::Vector3d(0, 0, 9.80665));
        f.imu.push_back(s);
    }
    return f;
}

}  // namespace spanbench::synthetic
