// Protection levels and the Stanford diagram's counts against closed forms, a synthetic run
// whose covariance is the truth (its misleading-information rate is the integrity risk), and a
// report where a category has no frame (null, never 0).
#include "spanbench/loop/integrity.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>
#include <string>

#include "spanbench/loop/experiment.hpp"

namespace spanbench::loop {
namespace {

TEST(Integrity, KFactorsAreTheNormalAndChiSquareQuantiles) {
    // Two-sided normal quantiles (any table): 1.959964 at 5 %, 2.575829 at 1 %, 5.326724 at
    // 1e-7 (DO-229's K_V of 5.33).
    EXPECT_NEAR(VerticalK(0.05), 1.959964, 1e-6);
    EXPECT_NEAR(VerticalK(0.01), 2.575829, 1e-6);
    EXPECT_NEAR(VerticalK(1e-7), 5.326724, 1e-6);
    for (double risk : {0.3, 1e-3, 1e-9}) {
        EXPECT_NEAR(std::erfc(VerticalK(risk) / std::sqrt(2.0)) / risk, 1.0, 1e-9);
    }
    // Chi-square, 2 dof: P(r^2 / sigma^2 > K^2) = exp(-K^2 / 2).
    EXPECT_NEAR(HorizontalK(1e-7), std::sqrt(-2.0 * std::log(1e-7)), 1e-12);
    EXPECT_NEAR(std::exp(-0.5 * std::pow(HorizontalK(0.01), 2)), 0.01, 1e-12);
    EXPECT_THROW(VerticalK(0.0), std::invalid_argument);
    EXPECT_THROW(HorizontalK(1.0), std::invalid_argument);
}

TEST(Integrity, LevelsFromTheCovariancesMajorAxisAndVerticalSigma) {
    const double risk = 1e-5;
    Eigen::Matrix3d p = Eigen::Vector3d(1.0, 4.0, 9.0).asDiagonal();
    ProtectionLevels pl = LevelsOf(p, risk);
    EXPECT_NEAR(pl.horizontal_m, 2.0 * HorizontalK(risk), 1e-12);
    EXPECT_NEAR(pl.vertical_m, 3.0 * VerticalK(risk), 1e-12);
    // Turned 30 deg about z: the same major axis.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).matrix();
    pl = LevelsOf(r * p * r.transpose(), risk);
    EXPECT_NEAR(pl.horizontal_m, 2.0 * HorizontalK(risk), 1e-9);
}

TEST(Integrity, StanfordRegions) {
    StanfordCounts c;
    c.Add(0.1, 0.5, 1.0);       // normal
    c.Add(0.5, 0.5, 1.0);       // normal (PE = PL)
    c.Add(0.6, 0.5, 1.0);       // misleading
    c.Add(1.0, 0.5, 1.0);       // hazardously misleading (PE = AL)
    c.Add(5.0, 0.9, 1.0);       // hazardously misleading
    c.Add(0.2, 1.0, 1.0);       // unavailable (PL = AL)
    c.Add(3.0, 2.0, 1.0);       // unavailable, misleading
    c.Add(0.2, INFINITY, 1.0);  // unavailable: no level stated
    EXPECT_EQ(c.frames, 8);
    EXPECT_EQ(c.normal, 2);
    EXPECT_EQ(c.misleading, 1);
    EXPECT_EQ(c.hazardous, 2);
    EXPECT_EQ(c.unavailable, 3);
    EXPECT_EQ(c.unavailable_misleading, 1);
    EXPECT_DOUBLE_EQ(c.availability(), 5.0 / 8.0);
    EXPECT_DOUBLE_EQ(c.misleading_rate(), 4.0 / 8.0);
    EXPECT_DOUBLE_EQ(c.hazardous_rate(), 2.0 / 8.0);
}

// Errors drawn from the covariance the method reports: the misleading rate is the risk, within
// the binomial 99.9 % interval, on both axes.
TEST(Integrity, ATrueCovarianceMisleadsAtTheRisk) {
    IntegritySettings s;
    s.risk = 0.01;
    s.horizontal_alert_m = s.vertical_alert_m = 100.0;
    const Eigen::Matrix3d p = Eigen::Vector3d(0.04, 0.04, 0.09).asDiagonal();  // circular xy
    const ProtectionLevels pl = LevelsOf(p, s.risk);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    IntegrityResult r;
    const int frames = 40000;
    for (int k = 0; k < frames; ++k) {
        AddFrame(r, Eigen::Vector3d(0.2 * n(rng), 0.2 * n(rng), 0.3 * n(rng)), pl, false, s);
    }
    const double half = 3.29 * std::sqrt(s.risk * (1 - s.risk) / frames);
    EXPECT_NEAR(r.horizontal.misleading_rate(), s.risk, half);
    EXPECT_NEAR(r.vertical.misleading_rate(), s.risk, half);
    EXPECT_EQ(r.ok_frames, frames);
    EXPECT_EQ(r.horizontal.hazardous, 0);
}

// A lost frame has raised the alarm: unavailable whatever its covariance, never hazardous.
TEST(Integrity, LostFramesStateNoLevel) {
    IntegrityResult r;
    AddFrame(r, Eigen::Vector3d(50, 0, 0), LevelsOf(1e-4 * Eigen::Matrix3d::Identity(), 1e-7), true,
             {});
    EXPECT_EQ(r.lost_frames, 1);
    EXPECT_EQ(r.horizontal.unavailable, 1);
    EXPECT_EQ(r.horizontal.hazardous, 0);
    EXPECT_FALSE(std::isfinite(r.horizontal_level_m[0]));
}

// A run with a covariance on every frame: the report's counts are the diagram's (each frame's
// error and level classified again), and a run without cruise frames reports null there.
TEST(Integrity, ReportCarriesTheDiagramsCountsAndNullForEmptyCategories) {
    std::vector<io::StampedPose> gt;
    MethodRun run;
    run.name = "x";
    for (int i = 0; i < 40; ++i) {
        io::StampedPose p;
        p.t = 0.1 * i;
        p.T.translation() = Eigen::Vector3d(0.0, 0.0, 10.0);  // at rest: no cruise frames
        gt.push_back(p);
        p.T.translation() += Eigen::Vector3d(0.05 * i, 0.0, 0.02 * i);
        run.estimate.push_back(p);
        run.log.push_back({i, p.t, 1.0, localizer::Status::kOk, 0.0, 1, true,
                           0.0025 * Eigen::Matrix3d::Identity()});
    }
    worlds::World world;
    ScoreSettings settings;
    settings.cruise_speed_mps = 5.0;
    const MethodResult m = ScoreRun(run, gt, world, settings);
    StanfordCounts again;
    for (std::size_t k = 0; k < m.integrity.horizontal_error_m.size(); ++k) {
        again.Add(m.integrity.horizontal_error_m[k], m.integrity.horizontal_level_m[k], 1.0);
    }
    EXPECT_EQ(again.frames, 40);
    EXPECT_EQ(again.hazardous, m.integrity.horizontal.hazardous);
    EXPECT_EQ(again.misleading, m.integrity.horizontal.misleading);
    EXPECT_GT(m.integrity.horizontal.hazardous, 0);  // 1 m and beyond from frame 20 on
    RunResult result;
    result.methods.push_back(m);
    const YAML::Node n = YAML::Load(RunEntryJson(result));
    const YAML::Node x = n["methods"]["x"];
    EXPECT_EQ(x["integrity"]["horizontal"]["hazardous"].as<int>(),
              m.integrity.horizontal.hazardous);
    EXPECT_EQ(x["cruise"]["frames"].as<int>(), 0);
    EXPECT_TRUE(x["cruise"]["ate_m"]["mean"].IsNull());
}

TEST(Integrity, ChiSquareQuantilesAgainstATable) {
    // Any chi-square table: (p, dof) -> quantile.
    EXPECT_NEAR(ChiSquareQuantile(0.025, 3), 0.2158, 1e-4);
    EXPECT_NEAR(ChiSquareQuantile(0.975, 3), 9.3484, 1e-4);
    EXPECT_NEAR(ChiSquareQuantile(0.025, 30), 16.7908, 1e-4);
    EXPECT_NEAR(ChiSquareQuantile(0.975, 30), 46.9792, 1e-4);
    EXPECT_NEAR(ChiSquareQuantile(0.5, 2), 2.0 * std::log(2.0), 1e-9);  // exp(-x/2) = 1/2
    EXPECT_NEAR(ChiSquareQuantile(0.975, 300), 349.874, 1e-3);
}

TEST(Integrity, AneesIntervalOverSeeds) {
    // Ten runs of a 3-dof error: [chi2_0.025(30), chi2_0.975(30)] / 30 = [0.560, 1.566].
    const AneesTest t = TestAnees(std::vector<double>(10, 1.0), 3);
    EXPECT_NEAR(t.lo, 16.7908 / 30, 1e-5);
    EXPECT_NEAR(t.hi, 46.9792 / 30, 1e-5);
    EXPECT_STREQ(t.verdict(), "consistent");
    EXPECT_STREQ(TestAnees(std::vector<double>(10, 2.0), 3).verdict(), "over-confident");
    EXPECT_STREQ(TestAnees(std::vector<double>(10, 0.3), 3).verdict(), "under-confident");
    // Runs of a consistent estimator: the test holds in about 95 % of draws.
    std::mt19937_64 rng(9);
    std::chi_squared_distribution<double> chi2(3.0);
    int inside = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<double> runs;
        for (int r = 0; r < 10; ++r) runs.push_back(chi2(rng) / 3.0);
        inside += std::string(TestAnees(runs, 3).verdict()) == "consistent";
    }
    EXPECT_NEAR(inside / 2000.0, 0.95, 0.015);
}

}  // namespace
}  // namespace spanbench::loop
