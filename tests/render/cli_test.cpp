// `spanbench render` and `spanbench plot` end to end, as a user runs them: headless (DISPLAY
// unset), on a recorded flight, with EGL broken on purpose, and with bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "spanbench/loop/world_scan.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/recipe.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string err;
};

// Runs the CLI with `env` prefixed (e.g. "A=b"), DISPLAY always unset; stderr captured.
CliRun Cli(const std::string& args, const std::string& env = "") {
    const fs::path err =
        fs::temp_directory_path() / ("spanbench_cli_test_" + std::to_string(::getpid()) + ".err");
    const std::string cmd = "env -u DISPLAY " + env + " " + SPANBENCH_CLI + " " + args +
                            " >/dev/null 2>" + err.string();
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    return r;
}

// One small world and a three-scan flight beside its first span, shared by all tests.
class CliTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        // One directory per process: ctest runs the tests of this suite in parallel.
        dir_ = new fs::path(fs::temp_directory_path() /
                            ("spanbench_cli_render_" + std::to_string(::getpid())));
        fs::remove_all(*dir_);
        worlds::WorldRecipe recipe;
        recipe.towers = 2;
        recipe.terrain.margin_m = 60.0;
        worlds::ResolveClassDefaults(recipe);
        const worlds::World world = worlds::GenerateWorld(recipe);
        worlds::SaveWorld(world, (*dir_ / "world").string());
        sim::RecordOptions o;
        o.out_dir = (*dir_ / "flight").string();
        o.setup.world_dir = (*dir_ / "world").string();
        o.setup.max_frames = 3;
        sim::RecordFlight(world, o);
        // An estimate 0.8 m off the ground truth.
        auto gt = io::ReadTum((*dir_ / "flight" / "groundtruth.tum").string());
        for (auto& p : gt) p.T.translation().y() += 0.8;
        io::WriteTum((*dir_ / "estimate_shifted.tum").string(), gt);
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }
    static std::string P(const std::string& name) { return (*dir_ / name).string(); }
    static fs::path* dir_;
};
fs::path* CliTest::dir_ = nullptr;

TEST_F(CliTest, ChaseSnapshotOfARecordedFrame) {
    const std::string out = P("chase.png");
    const CliRun r = Cli("render --world " + P("world") + " --flight " + P("flight") +
                         " --estimate " + P("estimate_shifted.tum") +
                         " --view chase --frame 1 --width 480 --height 270 --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const cv::Mat img = cv::imread(out);
    ASSERT_EQ(img.cols, 480);
    ASSERT_EQ(img.rows, 270);
    // Not one flat colour: the world, the scan and the legend are there.
    cv::Scalar mean, dev;
    cv::meanStdDev(img, mean, dev);
    EXPECT_GT(dev[0] + dev[1] + dev[2], 30.0);
}

// The scan placed in the world (pose at each point's own time) lands on the world: conductor
// returns lie on their catenaries, the brute-force distance to the nearest wire as the oracle.
TEST_F(CliTest, ScanPointsLandOnTheWires) {
    const worlds::World world = worlds::LoadWorld(P("world"));
    const sim::FlightReader flight(P("flight"));
    std::vector<double> d;
    for (int f = 0; f < flight.frame_count(); ++f) {
        const loop::WorldScan scan = loop::MakeWorldScan(flight.Frame(f), flight.record());
        ASSERT_EQ(scan.points.size(), scan.labels.size());
        for (std::size_t i = 0; i < scan.points.size(); ++i) {
            if (scan.labels[i] != worlds::Label::kConductor) continue;
            double nearest = 1e300;
            for (const worlds::Wire& w : world.wires) {
                nearest = std::min(nearest, w.curve.Distance(scan.points[i]));
            }
            d.push_back(nearest);
        }
    }
    ASSERT_GT(d.size(), 20u);
    std::sort(d.begin(), d.end());
    // Range noise and the beam footprint spread returns by centimetres; a pose error of one
    // scan's motion (5.6 m/s × 0.1 s) would move them by decimetres.
    EXPECT_LT(d[d.size() / 2], 0.05);
    EXPECT_LT(d.back(), 0.3);
}

TEST_F(CliTest, SameInputGivesTheSameFile) {
    auto bytes = [](const std::string& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string args = "render --world " + P("world") + " --flight " + P("flight") +
                             " --view top --extent-m 150 --frame 2 --width 400 --height 300";
    ASSERT_EQ(Cli(args + " --out " + P("a.png")).code, 0);
    ASSERT_EQ(Cli(args + " --out " + P("b.png")).code, 0);
    const std::string a = bytes(P("a.png"));
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, bytes(P("b.png")));
}

TEST_F(CliTest, FallsBackToOsmesaWhenEglHasNoVendor) {
    const CliRun r = Cli("render --world " + P("world") + " --view top --width 320 --height 180 " +
                             "--out " + P("top.png"),
                         "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("fell back to osmesa"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(P("top.png")));
}

TEST_F(CliTest, ClearErrorWhenTheForcedBackendFails) {
    const CliRun r =
        Cli("render --world " + P("world") + " --view top --backend egl --out " + P("never.png"),
            "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
    EXPECT_EQ(r.code, 3);  // the output cannot be made; not a bug (exit 1)
    EXPECT_NE(r.err.find("no headless OpenGL backend works"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(P("never.png")));
}

TEST_F(CliTest, BadRenderInputExitsTwo) {
    EXPECT_EQ(Cli("render --world " + P("nowhere") + " --view top --out x.png").code, 2);
    EXPECT_EQ(Cli("render --world " + P("world") + " --view side --span 7 --out x.png").code, 2);
    const CliRun r =
        Cli("render --world " + P("world") + " --flight " + P("flight") + " --frame 3 --out x.png");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("the flight has 3 frames"), std::string::npos) << r.err;
}

TEST_F(CliTest, ErrorPlotOfAnEstimate) {
    const std::string out = P("errors.png");
    const CliRun r = Cli("plot --flight " + P("flight") + " --estimate " +
                         P("estimate_shifted.tum") + " --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("shifted"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("translation mean 0.800 m"), std::string::npos) << r.err;
    const cv::Mat img = cv::imread(out);
    EXPECT_EQ(img.cols, 1200);
    EXPECT_EQ(img.rows, 800);
}

TEST_F(CliTest, SeriesPlotFromCsv) {
    std::ofstream(P("sweep.csv")) << "speed_kmh,ate_secant,ate_csm\n5,0.2,0.5\n10,0.3,0.9\n";
    const CliRun ok = Cli("plot --csv " + P("sweep.csv") +
                          " --x speed_kmh --y ate_secant,ate_csm --out " + P("sweep.png"));
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(cv::imread(P("sweep.png")).cols, 1000);
    const CliRun bad =
        Cli("plot --csv " + P("sweep.csv") + " --x speed --y ate_csm --out " + P("bad.png"));
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("sweep.csv:1: speed: no such column"), std::string::npos) << bad.err;
}

TEST_F(CliTest, MissingGnuplotIsExitThreeNotABug) {
    const CliRun r = Cli("plot --flight " + P("flight") + " --estimate " +
                         P("estimate_shifted.tum") + " --out " + P("no_gnuplot.png"),
                         "PATH=/nonexistent");
    EXPECT_EQ(r.code, 3) << r.err;  // was exit 1, "internal error"
    EXPECT_NE(r.err.find("cannot run gnuplot (install gnuplot-nox)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(P("no_gnuplot.png")));
}

TEST_F(CliTest, MissingPlotInputExitsTwoNamingTheFile) {
    const CliRun r = Cli("plot --flight " + P("flight") + " --estimate " + P("estimate_gone.tum") +
                         " --out " + P("x.png"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("estimate_gone.tum: no such file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(P("x.png")));
}

}  // namespace
}  // namespace spanbench
