// TrimStringEnds on an analytic fixture: a catenary's returns with a few centimetres of
// scatter, and at one end a tension string in line with it whose sheds spread the returns over
// their radius. The string goes, the conductor stays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "map_builder_steps.hpp"
#include "spanbench/localizer/wire_fit.hpp"

namespace spanbench::localizer {
namespace {

constexpr double kA = 1500.0;    // catenary parameter [m]
constexpr double kSpan = 200.0;  // along x [m]

double Height(double x) { return 30.0 + kA * (std::cosh((x - 0.5 * kSpan) / kA) - 1.0); }

struct Fixture {
    std::vector<Eigen::Vector3f> points;
    std::vector<int> group;
    int string_points = 0;
};

// Conductor returns every 2 cm (a mapping pass's density, 25 per stretch) from x = string_m to the
// span's end, 2 cm height scatter; the string's from x = 0 to string_m, straight at the clamp's
// height, heights uniform over +-0.13 m.
Fixture Make(double string_m, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::uniform_real_distribution<double> shed(-0.13, 0.13);
    Fixture f;
    for (double x = 0.0; x <= kSpan; x += 0.02) {
        const bool string = x < string_m;
        const double z = string ? Height(string_m) + shed(rng) : Height(x) + noise(rng);
        f.points.emplace_back(float(x), float(noise(rng)), float(z));
        f.group.push_back(int(f.points.size()) - 1);
        f.string_points += string;
    }
    return f;
}

WireModel Fit(const Fixture& f, const std::vector<int>& group) {
    std::vector<Eigen::Vector3d> pts;
    for (int i : group) pts.push_back(f.points[i].cast<double>());
    const WireFitResult r = FitWire(pts, MapBuildConfig{}.fit);
    EXPECT_TRUE(r.ok);
    return r.model;
}

TEST(TrimStringEnds, TakesTheStringOffAndKeepsTheConductor) {
    const MapBuildConfig c;
    for (const double string_m : {1.6, 2.5, 4.2}) {  // 110, 220, 400 kV strings
        const Fixture f = Make(string_m, 7);
        std::vector<int> group = f.group;
        for (int round = 0; round < 3; ++round) {  // as BuildPriorMaps: trim, refit
            std::vector<int> kept = TrimStringEnds(f.points, group, Fit(f, group), c);
            if (kept.size() == group.size()) break;
            group = std::move(kept);
        }
        int string_left = 0, conductor_lost = 0;
        std::vector<std::uint8_t> in(f.points.size(), 0);
        for (int i : group) in[i] = 1;
        for (std::size_t i = 0; i < f.points.size(); ++i) {
            const bool string = f.points[i].x() < string_m;
            string_left += string && in[i];
            conductor_lost += !string && !in[i];
        }
        SCOPED_TRACE(string_m);
        EXPECT_LE(string_left, 25);     // one 0.5 m stretch at most
        EXPECT_LE(conductor_lost, 50);  // 1 m at most
    }
}

TEST(TrimStringEnds, LeavesABareConductorWhole) {
    const Fixture f = Make(0.0, 11);
    const std::vector<int> kept = TrimStringEnds(f.points, f.group, Fit(f, f.group), {});
    EXPECT_EQ(kept.size(), f.group.size());
}

TEST(TrimStringEnds, OffWhenStringMaxIsZero) {
    const Fixture f = Make(4.2, 3);
    MapBuildConfig c;
    c.string_max_m = 0.0;
    EXPECT_EQ(TrimStringEnds(f.points, f.group, Fit(f, f.group), c).size(), f.group.size());
}

}  // namespace
}  // namespace spanbench::localizer
