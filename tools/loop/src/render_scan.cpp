#include "spanbench/loop/render_scan.hpp"

#include <algorithm>
#include <cmath>

#include "spanbench/loop/errors.hpp"
#include "spanbench/render/colors.hpp"
#include "spanbench/render/scene_builder.hpp"

namespace spanbench::loop {

ColorMode ParseColor(const std::string& s) {
    if (s == "label") return ColorMode::kLabel;
    if (s == "intensity") return ColorMode::kIntensity;
    if (s == "ring") return ColorMode::kRing;
    if (s == "error") return ColorMode::kError;
    throw InputError("--color must be label, intensity, ring or error, got '" + s + "'");
}

std::pair<double, double> Range(std::vector<double> v, bool from_zero) {
    if (v.empty()) return {0.0, 1.0};
    std::sort(v.begin(), v.end());
    const double lo = from_zero ? 0.0 : v[v.size() / 100];
    double hi = v[v.size() - 1 - v.size() / 100];
    const double min_width = 1e-3 * std::max({1.0, std::abs(lo), std::abs(hi)});
    if (hi - lo < min_width) hi = lo + min_width;
    return {lo, hi};
}

void AddScan(const WorldScan& scan, ColorMode mode, const std::vector<Estimate>& estimates,
             float size_px, render::Scene& scene) {
    std::vector<Eigen::Vector3d> points = scan.points;
    std::vector<render::Rgb> colors;
    if (mode == ColorMode::kLabel) {
        for (auto l : scan.labels) colors.push_back(render::PointColor(l));
        render::AddLabelLegend(scan.labels, scene);
    } else if (mode == ColorMode::kRing) {
        for (int r : scan.ring) colors.push_back(render::RingColor(r));
        scene.legend.push_back({render::LegendEntry::Kind::kPoint, render::RingColor(0),
                                "scan points (colour = ring)"});
    } else {
        std::vector<double> value;
        std::string title;
        if (mode == ColorMode::kIntensity) {
            value.assign(scan.intensity.begin(), scan.intensity.end());
            title = "intensity";
        } else {
            if (estimates.empty()) throw InputError("--color error needs an --estimate");
            const Eigen::Isometry3d T_est = io::InterpolatePose(estimates[0].poses, scan.t_start);
            for (std::size_t i = 0; i < points.size(); ++i) {
                points[i] = T_est * scan.points_lidar[i];
                value.push_back((points[i] - scan.points[i]).norm());
            }
            title = "point error [m], " + estimates[0].name;
        }
        const auto [lo, hi] = Range(value, mode == ColorMode::kError);
        for (double x : value) colors.push_back(render::ScalarColor((x - lo) / (hi - lo)));
        scene.color_bar = {true, title, lo, hi};
    }
    render::AddPoints(points, colors, size_px, scene);
}

}  // namespace spanbench::loop
