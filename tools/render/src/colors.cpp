#include "spanbench/render/colors.hpp"

#include <algorithm>
#include <cmath>

namespace spanbench::render {

using worlds::Label;

Rgb SurfaceColor(Label label) {
    switch (label) {
        case Label::kTerrain:
            return {176, 186, 146};
        case Label::kTower:
            return {92, 98, 110};
        case Label::kInsulator:
            return {160, 96, 52};
        case Label::kConductor:  // aluminium grey: apart from the ground truth's black line
            return {140, 142, 150};
        case Label::kShieldWire:
            return {96, 100, 128};
        case Label::kVegetation:
            return {66, 116, 64};
        case Label::kOutlier:
            return {200, 0, 0};
        case Label::kNone:
            break;
    }
    return {128, 128, 128};
}

Rgb PointColor(Label label) {
    switch (label) {
        case Label::kTerrain:
            return {120, 120, 120};
        case Label::kTower:
            return {0, 114, 178};
        case Label::kInsulator:
            return {230, 159, 0};
        case Label::kConductor:
            return {213, 94, 0};
        case Label::kShieldWire:
            return {204, 121, 167};
        case Label::kVegetation:
            return {0, 158, 115};
        case Label::kOutlier:
            return {240, 228, 66};
        case Label::kNone:
            break;
    }
    return {0, 0, 0};
}

Rgb ScalarColor(double t) {
    // viridis sampled at nine evenly spaced stops, linearly interpolated.
    static const unsigned char kStops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                               {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                               {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
    if (!std::isfinite(t)) t = 0.0;
    const double x = std::clamp(t, 0.0, 1.0) * 8.0;
    const int i = std::min(static_cast<int>(x), 7);
    const double f = x - i;
    auto mix = [&](int c) {
        return static_cast<std::uint8_t>(
            std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
    };
    return {mix(0), mix(1), mix(2)};
}

Rgb RingColor(int ring) {
    // Hues spaced by the golden angle, so neighbouring rings differ strongly.
    const double h = std::fmod(std::abs(ring) * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.85, v = 0.92;
    const int sector = static_cast<int>(h);
    const double f = h - sector;
    const double p = v * (1 - s), q = v * (1 - s * f), u = v * (1 - s * (1 - f));
    double r = v, g = u, b = p;
    switch (sector) {
        case 1:
            r = q, g = v, b = p;
            break;
        case 2:
            r = p, g = v, b = u;
            break;
        case 3:
            r = p, g = q, b = v;
            break;
        case 4:
            r = u, g = p, b = v;
            break;
        case 5:
            r = v, g = p, b = q;
            break;
        default:
            break;
    }
    auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(255.0 * c)); };
    return {byte(r), byte(g), byte(b)};
}

Rgb TrajectoryColor(int index) {
    static const Rgb kColors[] = {{200, 0, 160}, {0, 150, 220},  {220, 30, 30}, {0, 130, 60},
                                  {150, 90, 0},  {110, 60, 200}, {230, 140, 0}};
    if (index <= 0) return {15, 15, 15};
    return kColors[(index - 1) % 7];
}

Rgb Shade(const Rgb& color, const Eigen::Vector3d& normal, const Lighting& lighting) {
    const double n = normal.norm();
    const double lambert = n > 0.0 ? std::abs(normal.dot(lighting.to_light)) / n : 1.0;
    const double k = lighting.ambient + (1.0 - lighting.ambient) * lambert;
    auto scale = [k](std::uint8_t c) {
        return static_cast<std::uint8_t>(std::clamp(std::lround(c * k), 0L, 255L));
    };
    return {scale(color.r), scale(color.g), scale(color.b)};
}

}  // namespace spanbench::render
