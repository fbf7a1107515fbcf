// Embeds the installed localizer without YAML: builds every method from DefaultConfig(name),
// feeds it an empty frame (expects kLost) and a tiny frame of a box seen from inside.
#include <cmath>
#include <cstdio>

#include "spanbench/localizer/localizer.hpp"

namespace loc = spanbench::localizer;

namespace {

// Points on the walls of a 10 m box around the sensor, one revolution of 0.1 s.
loc::LidarFrame TinyFrame(double t) {
    loc::LidarFrame f;
    f.t_start = t;
    for (int i = 0; i < 400; ++i) {
        const double a = 2.0 * M_PI * i / 400.0, z = -1.0 + 0.01 * (i % 200);
        const double r = 5.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
        loc::LidarPoint p;
        p.p = Eigen::Vector3f(float(r * std::cos(a)), float(r * std::sin(a)), float(z));
        p.time_s = float(0.1 * i / 400.0);
        f.points.push_back(p);
    }
    return f;
}

}  // namespace

int main() {
    loc::PriorMap map;
    for (const auto& p : TinyFrame(0.0).points) map.towers.push_back(p.p);
    int failures = 0;
    for (const std::string& name : loc::LocalizerNames()) {
        loc::MethodConfig config = loc::DefaultConfig(name);
        auto method = loc::MakeLocalizer(config, map, {});
        const loc::FrameResult lost = method->process(loc::LidarFrame{}, {});
        const loc::FrameResult r0 = method->process(TinyFrame(0.1), {});
        const loc::FrameResult r1 = method->process(TinyFrame(0.2), {});
        const bool ok = method->name() == name && lost.status == loc::Status::kLost &&
                        r0.status != loc::Status::kLost && r1.T_map_lidar.matrix().allFinite() &&
                        r1.T_map_lidar.translation().norm() < 1.0;
        std::printf("%s: empty %s, tiny %s / %s, |t| %.3f m\n", name.c_str(),
                    loc::StatusName(lost.status), loc::StatusName(r0.status),
                    loc::StatusName(r1.status), r1.T_map_lidar.translation().norm());
        failures += !ok;
    }
    return failures == 0 ? 0 : 1;
}
