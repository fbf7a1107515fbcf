// The bound's per-frame table and its summary over the scored frames, the span axes, and the
// sensor's side of its options.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "spanbench/loop/bound.hpp"

namespace spanbench::loop {

Eigen::Matrix3d SpanAxes(const worlds::World& world, const Eigen::Vector3d& position) {
    Eigen::Vector2d dir = Eigen::Vector2d::UnitX();
    if (world.towers.size() >= 2) {
        const worlds::Zone zone = world.ZoneAt(position.head<2>());
        const int s = std::min<int>(zone.index, static_cast<int>(world.towers.size()) - 2);
        dir = (world.towers[s + 1].base - world.towers[s].base).head<2>().normalized();
    }
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d(dir.x(), dir.y(), 0.0);
    axes.col(1) = Eigen::Vector3d(-dir.y(), dir.x(), 0.0);
    axes.col(2) = Eigen::Vector3d::UnitZ();
    return axes;
}

int GroundTile(const Eigen::Vector3d& w) {
    const int ix = static_cast<int>(std::floor(w.x() / kGroundTileM));
    const int iy = static_cast<int>(std::floor(w.y() / kGroundTileM));
    return (std::clamp(ix, -16000, 16000) + 16384) * 32768 + std::clamp(iy, -16000, 16000) + 16384;
}

void SetSensor(BoundOptions* o, const sim::LidarConfig& lidar,
               const sim::ReturnEffectsConfig& returns) {
    o->range_noise_sigma_m = lidar.range_noise_sigma_m;
    o->footprint = sim::BeamFootprint(lidar);
    o->energy_reference_range_m = lidar.energy_reference_range_m;
    o->min_return_energy = lidar.min_return_energy;
    o->returns = returns;
}

std::string BoundCsv(const std::vector<FrameBound>& frames) {
    std::string out = "t,along_m,lateral_m,vertical_m,zone,wire_returns,tower_returns,map_states\n";
    char line[200];
    for (const FrameBound& f : frames) {
        std::snprintf(line, sizeof(line), "%.6f,%.6g,%.6g,%.6g,%s%d,%d,%d,%d\n", f.t, f.along_m,
                      f.lateral_m, f.vertical_m,
                      f.zone.kind == worlds::Zone::Kind::kTower ? "T" : "S", f.zone.index,
                      f.wire_returns, f.tower_returns, f.map_states);
        out += line;
    }
    return out;
}

BoundSummary BoundRecursion::Summary(double t_from) const {
    BoundSummary s;
    std::vector<double> runs(std::max<int>(0, options_.monte_carlo_runs), 0.0);
    for (std::size_t k = 0; k < frames_.size(); ++k) {
        const FrameBound& f = frames_[k];
        if (f.zone.kind != worlds::Zone::Kind::kSpan || f.t < t_from) continue;
        for (std::size_t r = 0; k < run_along_sq_.size() && r < runs.size(); ++r)
            runs[r] += run_along_sq_[k][r];
        s.along_rms_m += f.along_m * f.along_m;
        s.lateral_rms_m += f.lateral_m * f.lateral_m;
        s.vertical_rms_m += f.vertical_m * f.vertical_m;
        ++s.span_frames;
    }
    if (s.span_frames > 0) {
        s.along_rms_m = std::sqrt(s.along_rms_m / s.span_frames);
        s.lateral_rms_m = std::sqrt(s.lateral_rms_m / s.span_frames);
        s.vertical_rms_m = std::sqrt(s.vertical_rms_m / s.span_frames);
        for (const double sq : runs) s.along_rms_runs_m.push_back(std::sqrt(sq / s.span_frames));
    }
    return s;
}

}  // namespace spanbench::loop
