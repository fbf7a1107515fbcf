// The loop's JSON writer and the report pieces built on it: valid JSON (read back by yaml-cpp,
// a JSON superset), escaping, nesting, misuse refused; the score object's keys; p95; timing.csv.
#include "spanbench/loop/json.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/localize.hpp"

namespace spanbench::loop {
namespace {

TEST(JsonWriter, NestedDocumentReadsBack) {
    JsonWriter j;
    j.BeginObject().Key("name").String("a \"quoted\"\\ name\n\x01");
    j.Key("n").Integer(-42).Key("x").Number(0.1234567891, 6).Key("ok").Bool(true);
    j.Break().Key("list").BeginArray().Number(1.5).Null().BeginObject().EndObject().EndArray();
    j.Key("nan").Number(std::numeric_limits<double>::quiet_NaN());
    j.EndObject();
    const YAML::Node n = YAML::Load(j.str());
    EXPECT_EQ(n["name"].as<std::string>(), "a \"quoted\"\\ name\n\x01");
    EXPECT_EQ(n["n"].as<int>(), -42);
    EXPECT_EQ(n["x"].as<std::string>(), "0.123457");
    EXPECT_TRUE(n["ok"].as<bool>());
    ASSERT_EQ(n["list"].size(), 3u);
    EXPECT_DOUBLE_EQ(n["list"][0].as<double>(), 1.5);
    EXPECT_TRUE(n["list"][1].IsNull());
    EXPECT_TRUE(n["nan"].IsNull());  // non-finite numbers are not JSON
}

TEST(JsonWriter, MisuseThrows) {
    EXPECT_THROW(JsonWriter().BeginObject().Integer(1), std::logic_error);  // value without key
    EXPECT_THROW(JsonWriter().BeginArray().Key("k"), std::logic_error);     // key in an array
    EXPECT_THROW(JsonWriter().BeginObject().str(), std::logic_error);       // unclosed
    EXPECT_THROW(JsonWriter().BeginArray().EndObject(), std::logic_error);
    EXPECT_THROW(JsonWriter().Integer(1).Integer(2), std::logic_error);  // two documents
}

TEST(Report, ScoreJsonHasTheReportKeys) {
    std::vector<io::StampedPose> gt;
    for (int i = 0; i <= 200; ++i) {
        io::StampedPose p;
        p.t = 0.1 * i;
        p.T.translation() = Eigen::Vector3d(i, 0.0, 30.0);
        gt.push_back(p);
    }
    const std::string j = ScoreJson(sim::ScoreTrajectory(gt, gt, nullptr));
    const YAML::Node n = YAML::Load(j);
    for (const char* key : {"ate_m", "are_deg", "along_span_m", "trans_err_pct",
                            "rot_err_deg_per_100m", "frames", "unmatched"}) {
        EXPECT_TRUE(n[key]) << key << " in " << j;
    }
    EXPECT_EQ(n["frames"].as<int>(), 201);
    EXPECT_EQ(n["ate_m"]["span"]["rmse"].as<double>(), 0.0);
}

TEST(Timing, NearestRankP95) {
    std::vector<double> ms;
    for (int i = 1; i <= 20; ++i) ms.push_back(21 - i);  // 20 .. 1, unsorted on purpose
    const FrameTiming t = TimingOf(ms);
    EXPECT_DOUBLE_EQ(t.mean, 10.5);
    EXPECT_DOUBLE_EQ(t.p95, 19.0);  // 19 of 20 frames at or below
    EXPECT_DOUBLE_EQ(t.max, 20.0);
    EXPECT_DOUBLE_EQ(TimingOf({7.0}).p95, 7.0);
    EXPECT_DOUBLE_EQ(TimingOf({}).mean, 0.0);
}

TEST(Timing, CsvKeepsOtherMethodsRowsAndReplacesItsOwn) {
    MethodRun a;
    a.name = "csm";
    a.log.push_back({0, 1.5, 2.25, localizer::Status::kDegraded, 0.5, 1, true,
                     Eigen::Vector3d(0.01, 0.04, 0.0009).asDiagonal()});
    const std::string previous =
        "method,frame,t,wall_ms,status,score,iterations\n"
        "ndt,0,1.500000,3.000,ok,0.9000,4\n"
        "csm,0,1.500000,9.000,ok,0.1000,1\n";
    const std::string csv = TimingCsv({a}, previous);
    EXPECT_EQ(csv,
              "method,frame,t,wall_ms,status,score,iterations,sigma_x_m,sigma_y_m,sigma_z_m\n"
              "ndt,0,1.500000,3.000,ok,0.9000,4,,,\n"
              "csm,0,1.500000,2.250,degraded,0.5000,1,0.1,0.2,0.03\n");
}

// Integrity: a frame counts as confidently wrong when it is off by more than the threshold
// while its status is ok by the protection-level rule (both levels under their alert limits):
// a frame without a covariance (no level) or lost never counts.
TEST(Report, ConfidentlyWrongFramesCountOkFramesOverTheThreshold) {
    std::vector<io::StampedPose> gt;
    MethodRun run;
    run.name = "x";
    const localizer::Status status[] = {localizer::Status::kOk, localizer::Status::kOk,
                                        localizer::Status::kDegraded, localizer::Status::kLost,
                                        localizer::Status::kOk};
    const double offset[] = {0.5, 4.0, 9.0, 9.0, 3.5};
    for (int i = 0; i < 5; ++i) {
        io::StampedPose p;
        p.t = 0.1 * i;
        p.T.translation() = Eigen::Vector3d(i, 0, 0);
        gt.push_back(p);
        p.T.translation().y() += offset[i];
        run.estimate.push_back(p);
        // sigma 0.1 m: HPL 0.57 m, VPL 0.53 m, under the 1 m alert limits; frame 2 states none.
        run.log.push_back(
            {i, p.t, 1.0, status[i], 0.0, 1, i != 2, 0.01 * Eigen::Matrix3d::Identity()});
    }
    worlds::World world;
    EXPECT_EQ(ScoreRun(run, gt, world, {0.0, 3.0}).confidently_wrong_frames, 2);
    EXPECT_EQ(ScoreRun(run, gt, world, {0.0, 3.8}).confidently_wrong_frames, 1);
    const std::string j = ScoreJson(ScoreRun(run, gt, world).score);
    const YAML::Node n = YAML::Load(j);
    EXPECT_TRUE(n["areas"]["A"]["ate_m"]["mean"]);
    EXPECT_EQ(n["cruise"]["frames"].as<int>(), 5);
}

}  // namespace
}  // namespace spanbench::loop
