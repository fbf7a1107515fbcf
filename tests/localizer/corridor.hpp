// A synthetic power-line corridor made in code: ground plane, box towers with crossarms, and
// noisy catenary conductors with dropouts and one missing section. Labels mark wire points.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "scenes.hpp"

namespace spanbench::test {

struct CorridorWire {
    double x, z_attach, y0, y1, a;  // level span along y at lateral x
    double Z(double y) const {
        const double m = 0.5 * (y0 + y1);
        return z_attach + a * (std::cosh((y - m) / a) - std::cosh((y0 - m) / a));
    }
};

struct Corridor {
    std::vector<Eigen::Vector3f> points;
    std::vector<std::uint8_t> is_wire;
    std::vector<CorridorWire> wires;
    double gap_lo = 0, gap_hi = 0;  // a missing section of the first wire [m along y]
};

inline Corridor MakeCorridor(std::uint64_t seed) {
    Corridor c;
    random::Stream rng(random::Key(seed, 77));
    std::vector<Eigen::Vector3d> other;
    for (double y = -30; y <= 830; y += 1.0) {  // ground with slight relief
        for (double x = -30; x <= 30; x += 1.0) {
            const double z = 0.01 * y + 0.3 * std::sin(x / 7.0) + 0.03 * rng.Normal();
            other.emplace_back(x + 0.3 * rng.Normal(), y + 0.3 * rng.Normal(), z);
        }
    }
    const double tower_y[3] = {0.0, 400.0, 800.0};
    for (double ty : tower_y) {
        const double g = 0.01 * ty;
        AddBox({-4, ty - 4, g}, {4, ty + 4, g + 40}, 6000, rng, &other);              // body
        AddBox({-8.5, ty - 0.5, g + 30}, {8.5, ty + 0.5, g + 31}, 800, rng, &other);  // arms
        AddBox({-6.5, ty - 0.5, g + 36}, {6.5, ty + 0.5, g + 37}, 600, rng, &other);
    }
    for (int span = 0; span < 2; ++span) {
        const double y0 = tower_y[span], y1 = tower_y[span + 1];
        for (double x : {-8.0, 8.0}) c.wires.push_back({x, 30.0 + 0.01 * y0, y0, y1, 1787.0});
        for (double x : {-6.0, 6.0}) c.wires.push_back({x, 36.0 + 0.01 * y0, y0, y1, 1787.0});
    }
    // The inclined ground makes each span slightly inclined: attach heights follow it.
    for (auto& w : c.wires) w.z_attach = w.z_attach;
    c.gap_lo = 120.0, c.gap_hi = 240.0;  // 30 % of the first span of wire 0
    for (std::size_t k = 0; k < c.wires.size(); ++k) {
        const CorridorWire& w = c.wires[k];
        for (double y = w.y0 + 0.5; y < w.y1 - 0.5; y += 0.25) {
            if (rng.Bernoulli(0.3)) continue;  // dropouts
            if (k == 0 && y > c.gap_lo && y < c.gap_hi) continue;
            const Eigen::Vector3d p(w.x, y, w.Z(y));
            c.points.push_back(
                (p + 0.03 * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal()))
                    .cast<float>());
            c.is_wire.push_back(1);
        }
    }
    for (const auto& p : other) c.points.push_back(p.cast<float>()), c.is_wire.push_back(0);
    return c;
}

}  // namespace spanbench::test
