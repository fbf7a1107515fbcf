// Error plots and series plots: the numbers behind the curves, the PNG gnuplot writes, and the
// errors for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "spanbench/plot/error_plot.hpp"
#include "spanbench/plot/gnuplot.hpp"
#include "spanbench/plot/series_plot.hpp"

namespace spanbench::plot {
namespace {

namespace fs = std::filesystem;

// 5 m/s east for 20 s at 10 Hz.
std::vector<io::StampedPose> StraightFlight() {
    std::vector<io::StampedPose> gt;
    for (int i = 0; i < 200; ++i) {
        io::StampedPose p;
        p.t = 100.0 + 0.1 * i;
        p.T.translation() = Eigen::Vector3d(-20.0 + 0.5 * i, 3.0, 120.0);
        gt.push_back(p);
    }
    return gt;
}

// Ground truth offset by `offset_m` (along y) and rotated by `yaw_deg`.
Estimate Offset(const std::string& name, const std::vector<io::StampedPose>& gt, double offset_m,
                double yaw_deg, double dt_s = 0.0) {
    Estimate e{name, gt};
    for (auto& p : e.poses) {
        p.t += dt_s;
        p.T.translation().y() += offset_m;
        p.T.linear() = p.T.linear() *
                       Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).matrix();
    }
    return e;
}

// PNG width and height from the IHDR chunk.
std::pair<int, int> PngSize(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), 24);
    if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
    auto be = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
    return {be(16), be(20)};
}

TEST(ErrorsTest, MatchByTimestampAndMeasureBothErrors) {
    const auto gt = StraightFlight();
    const ErrorSeries s = ComputeErrors(gt, Offset("a", gt, 0.5, 2.0), 1e-3);
    ASSERT_EQ(s.distance_m.size(), gt.size());
    EXPECT_EQ(s.unmatched, 0);
    EXPECT_NEAR(s.distance_m.back(), 0.5 * 199, 1e-9);
    for (std::size_t i = 0; i < s.distance_m.size(); ++i) {
        EXPECT_NEAR(s.translation_m[i], 0.5, 1e-9);
        EXPECT_NEAR(s.rotation_deg[i], 2.0, 1e-9);
    }
    // 4 ms late: outside a 1 ms tolerance, inside a 10 ms one.
    EXPECT_EQ(ComputeErrors(gt, Offset("late", gt, 0, 0, 0.004), 1e-3).unmatched, 200);
    EXPECT_EQ(ComputeErrors(gt, Offset("late", gt, 0, 0, 0.004), 1e-2).unmatched, 0);
}

TEST(ErrorsTest, TowerZonesAlongTheFlight) {
    worlds::World w;
    w.recipe.tower_zone_radius_m = 10.0;
    for (int i = 0; i < 2; ++i) {
        worlds::Tower t;
        t.id = i;
        t.base = Eigen::Vector3d(40.0 * i, 3.0, 100.0);
        w.towers.push_back(t);
    }
    const auto zones = TowerZoneIntervals(w, StraightFlight());
    ASSERT_EQ(zones.size(), 2u);
    EXPECT_EQ(zones[0].label, "T0");
    EXPECT_NEAR(zones[0].begin_m, 10.0, 1e-9);  // x = −10 is 10 m into the flight
    EXPECT_NEAR(zones[0].end_m, 30.0, 1e-9);
    EXPECT_EQ(zones[1].label, "T1");
    EXPECT_NEAR(zones[1].begin_m, 50.0, 1e-9);
}

TEST(ErrorPlotTest, WritesAPngOfTheAskedSize) {
    PlotInput in;
    in.groundtruth = StraightFlight();
    in.estimates = {Offset("secant", in.groundtruth, 0.4, 0.5),
                    Offset("imu_csm", in.groundtruth, 1.2, 1.5),
                    Offset("unmatched", in.groundtruth, 0, 0, 0.05)};
    in.tower_zones = {{10.0, 30.0, "T0"}, {50.0, 70.0, "T1"}};
    in.title = "test flight";
    const std::string out = (fs::temp_directory_path() / "spanbench_error_plot.png").string();
    const ErrorPlotResult r = ErrorPlot(in, out);
    ASSERT_EQ(r.series.size(), 3u);
    ASSERT_EQ(r.skipped, std::vector<std::string>{"unmatched"});
    const auto [w, h] = PngSize(out);
    EXPECT_EQ(w, 1200);
    EXPECT_EQ(h, 800);
    EXPECT_GT(fs::file_size(out), 10000u);
    EXPECT_LT(fs::file_size(out), 5000000u);
    fs::remove(out);

    in.estimates = {Offset("unmatched", in.groundtruth, 0, 0, 0.05)};
    EXPECT_THROW(ErrorPlot(in, out), InputError);
    EXPECT_FALSE(fs::exists(out));
}

TEST(SeriesPlotTest, PlotsColumnsOfACsv) {
    const fs::path dir = fs::temp_directory_path();
    const std::string csv = (dir / "spanbench_sweep.csv").string();
    std::ofstream(csv) << "speed_kmh, ate_secant, ate_csm\n5,0.2,0.5\n10,0.25,0.9\n20,0.4,1.8\n";
    const std::string out = (dir / "spanbench_sweep.png").string();
    SeriesOptions o;
    o.title = "ATE against speed";
    o.y_label = "ATE [m]";
    SeriesPlot(csv, "speed_kmh", {"ate_secant", "ate_csm"}, out, o);
    const auto [w, h] = PngSize(out);
    EXPECT_EQ(w, 1000);
    EXPECT_EQ(h, 650);
    fs::remove(out);

    try {
        SeriesPlot(csv, "speed_kmh", {"ate_ndt"}, out);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("spanbench_sweep.csv:1: ate_ndt"), std::string::npos)
            << e.what();
    }
    std::ofstream(csv) << "speed_kmh,ate\n5,0.2\n10,abc\n";
    try {
        SeriesPlot(csv, "speed_kmh", {"ate"}, out);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(":3: ate: not a number"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(SeriesPlot((dir / "no_such.csv").string(), "x", {"y"}, out), InputError);
    EXPECT_FALSE(fs::exists(out));
    fs::remove(csv);
}

TEST(GnuplotTest, ScriptErrorsCarryGnuplotsMessage) {
    const std::string out = (fs::temp_directory_path() / "spanbench_bad.png").string();
    try {
        RunGnuplot("set output \"out.png\"\nplot \"missing.dat\"\n", {}, out);
        FAIL() << "expected PlotError";
    } catch (const PlotError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.dat"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace spanbench::plot
