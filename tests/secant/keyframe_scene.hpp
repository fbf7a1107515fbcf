// A level flight at constant velocity beside one analytic wire between two towers, over flat
// ground with poles, made in code for the secant key-frame tests: a perfect IMU, scans without
// motion distortion.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "spanbench/localizer/localizer.hpp"
#include "spanbench/localizer/wire_fit.hpp"

namespace spanbench::secant_scene {

// A 400 m catenary (a = 1787 m, sag ≈ 11.2 m) along +x from (0, 0, 25).
struct Wire {
    double a = 1787.0, L = 400.0, z0 = 25.0;
    Eigen::Vector3d Point(double s) const {
        return {s, 0.0, z0 + a * (std::cosh((s - L / 2) / a) - std::cosh(L / 2 / a))};
    }
};

// The two towers the wire hangs from: 2 m lattice columns up to its ends.
inline std::vector<Eigen::Vector3d> Towers(const Wire& w) {
    std::vector<Eigen::Vector3d> pts;
    for (double s : {0.0, w.L})
        for (double z = 0.0; z <= w.z0; z += 0.5)
            for (double dx : {-1.0, 1.0})
                for (double dy : {-1.0, 1.0}) pts.emplace_back(s + dx, dy, z);
    return pts;
}

inline localizer::PriorMap MapOf(const Wire& w) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= 800; ++i) pts.push_back(w.Point(w.L * i / 800));
    localizer::WireFitConfig cfg;
    cfg.error_threshold_m = 0.001;
    localizer::PriorMap map;
    map.wires.push_back(localizer::FitWire(pts, cfg).model);
    for (const auto& p : Towers(w)) map.towers.push_back(p.cast<float>());
    return map;
}

struct Flight {
    double s0 = 150.0;        ///< start, along the wire [m]
    double speed_mps = 10.0;  ///< 1 m a frame at 10 Hz
    double lateral_m = -15.0, below_wire_m = 5.0;
    int frames = 100;
    /// Frames whose scan shows the wire (all when empty).
    std::function<bool(int)> wire_visible;

    Eigen::Isometry3d Truth(const Wire& w, int k) const {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        const double s = s0 + speed_mps * 0.1 * k;
        T.translation() = Eigen::Vector3d(s, lateral_m, w.Point(s0).z() - below_wire_m);
        return T;
    }
};

// Ground every 3 m, poles every 15 m along both sides and the towers.
inline std::vector<Eigen::Vector3d> Scene(const Wire& w) {
    std::vector<Eigen::Vector3d> pts = Towers(w);
    for (double x = 0; x <= 400; x += 3.0)
        for (double y = -60; y <= 30; y += 3.0) pts.emplace_back(x, y, 0.0);
    for (double x = 3; x <= 400; x += 15.0)
        for (double y : {-35.0, 12.0})
            for (double z = 0.2; z <= 12.0; z += 0.2) pts.emplace_back(x + 0.1 * z, y, z);
    return pts;
}

struct Run {
    std::vector<localizer::FrameResult> results;
    std::vector<Eigen::Isometry3d> truth;
    /// Frames whose key-frame correction was accepted.
    std::vector<int> Corrected() const {
        std::vector<int> out;
        for (std::size_t k = 0; k < results.size(); ++k)
            if (results[k].iterations > 1) out.push_back(static_cast<int>(k));
        return out;
    }
};

/// Flies `flight` with `config`, started from the true pose times `start_error`.
inline Run Fly(const localizer::MethodConfig& config, const Flight& flight,
               const Eigen::Isometry3d& start_error = Eigen::Isometry3d::Identity()) {
    const Wire wire;
    const localizer::PriorMap map = MapOf(wire);
    const std::vector<Eigen::Vector3d> scene = Scene(wire);
    localizer::LocalizerInit init;
    init.T_map_lidar0 = start_error * flight.Truth(wire, 0);
    init.v_map0 = Eigen::Vector3d(flight.speed_mps, 0, 0);
    const auto loc = localizer::MakeLocalizer(config, map, init);
    Run run;
    for (int k = 0; k < flight.frames; ++k) {
        const double t = 0.1 * k;
        const Eigen::Isometry3d T = flight.Truth(wire, k);
        const Eigen::Isometry3d inv = T.inverse();
        localizer::LidarFrame frame;
        frame.t_start = t;
        auto add = [&](const Eigen::Vector3d& p_world) {
            const Eigen::Vector3d q = inv * p_world;
            if (q.norm() < 1.0 || q.norm() > 80.0) return;
            localizer::LidarPoint p;
            p.p = q.cast<float>();
            frame.points.push_back(p);
        };
        for (const auto& p : scene) add(p);
        if (!flight.wire_visible || flight.wire_visible(k)) {
            for (double s = 0; s <= wire.L; s += 0.5) add(wire.Point(s));
        }
        std::vector<localizer::ImuSample> imu;  // level, unaccelerated: f = +g up
        for (int i = k == 0 ? 0 : 20 * (k - 1) + 1; i <= 20 * k; ++i) {
            localizer::ImuSample s;
            s.t = i / 200.0;
            s.accel = Eigen::Vector3d(0, 0, 9.80665);
            imu.push_back(s);
        }
        run.results.push_back(loc->process(frame, imu));
        run.truth.push_back(T);
    }
    return run;
}

}  // namespace spanbench::secant_scene
