// The --force policy of every writer verb: an output is moved into place only onto a path that
// does not exist (or an empty file or folder), or onto an earlier output of the same kind when
// --force is given; anything else is exit 2 naming the path, refused before any work. The demo
// replaces its own earlier demo; localize adds a method to an earlier localize output.
#include "cli.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::bad_input {
namespace {

class ForceCases : public Corpus {
  protected:
    /// A folder that looks like an earlier output: `marker` in it, and a file of the user's.
    static std::string EarlierFolder(const std::string& name, const std::string& marker,
                                     const std::string& text = "old\n") {
        fs::create_directories(dir_ / name);
        Write(dir_ / name / marker, text);
        Write(dir_ / name / "notes.txt", "keep me\n");
        return Path(name);
    }
    static std::string EarlierFile(const std::string& name, const std::string& bytes) {
        Write(dir_ / name, bytes);
        return Path(name);
    }
    static std::string Gt() { return Path("flight") + "/groundtruth.tum"; }
};

constexpr const char* kExists = "exists; pass --force to replace it";
const std::string kPng("\x89PNG\r\n\x1a\n old picture", 20);

TEST_F(ForceCases, EveryWriterRefusesAnExistingOutputWithoutForce) {
    // Each was replaced without a word before (exit 0), the earlier output gone.
    const std::string w = " --world " + Path("world"), f = " --flight " + Path("flight");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"world --config " + Path("tiny.yaml") + " --out ", EarlierFolder("o_world", "world.yaml")},
        {"world --sample 1 --out ", EarlierFolder("o_samples", "samples.yaml")},
        {"fly" + w + " --flight configs/flights/inspect.yaml --frames 2 --out ",
         EarlierFolder("o_flight", "meta.yaml")},
        {"map" + w + " --frames 3 --out ", EarlierFolder("o_map", "map.yaml")},
        {"localize --map " + Path("no_map") + f + " --method csm --out ",
         EarlierFolder("o_est", "estimate_csm.tum")},
        {"run configs/experiments/default.yaml --out ", EarlierFolder("o_run", "report.json")},
        {"merge " + Path("s1") + " " + Path("s2") + " --out ",
         EarlierFolder("o_merge", "report.json")},
        {"demo --out ", EarlierFolder("o_demo", "report.json",
                                      "{\"schema\": \"spanbench.report/1\", \"name\": \"other\"}")},
        {"export" + f + " --format rosbag --out ", EarlierFile("o.bag", "#ROSBAG V2.0\nold")},
        {"export" + f + " --format kitti --out ", EarlierFolder("o_kitti", "calib.txt")},
        {"render" + w + f + " --width 64 --height 48 --supersample 1 --out ",
         EarlierFile("o_render.png", kPng)},
        {"render" + w + f + " --frames 0:2 --width 64 --height 48 --video ",
         EarlierFile("o.avi", std::string("RIFF\0\0\0\0AVI LIST", 16))},
        {"plot" + f + " --estimate " + Gt() + " --out ", EarlierFile("o_plot.png", kPng)},
        {"bound" + w + f + " --out ", EarlierFile("o_bound.csv", "t,along_m,lateral_m,x\n1\n")},
    };
    Write(dir_ / "o_est" / "timing.csv", "method\n");
    // What an output holds: its files, or a file's bytes.
    auto contents = [](const std::string& out) {
        if (fs::is_directory(out)) return Files(out);
        return std::map<std::string, std::string>{{"", Read(out)}};
    };
    for (const auto& [args, out] : cases) {
        const auto before = contents(out);
        ExpectRefused(Cli(args + out), {out + ": " + kExists});
        EXPECT_EQ(contents(out), before) << args;
    }
    for (const auto& e : fs::directory_iterator(dir_)) {  // refused before anything was staged
        EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    }
}

TEST_F(ForceCases, ForceReplacesOnlyAnEarlierOutputOfTheSameKind) {
    // A recorded flight of 3 frames, replaced by one of 2.
    const std::string flight = CopyFlight("again");
    ASSERT_TRUE(fs::exists(flight + "/scans/000002.pcd"));
    const CliRun fly = Cli(Fly(flight, "--frames 2 --force"));
    ASSERT_EQ(fly.code, 0) << fly.output;
    EXPECT_FALSE(fs::exists(flight + "/scans/000002.pcd"));
    EXPECT_TRUE(fs::exists(flight + "/meta.yaml"));
    // --force is no leave to replace an output of another kind, or a user's file.
    const std::string world_folder = EarlierFolder("a_world", "world.yaml");
    ExpectRefused(Cli(Fly(world_folder, "--frames 2 --force")),
                  {world_folder + ": exists and is not a flight recording (no meta.yaml); "
                                  "refusing to replace it"});
    EXPECT_EQ(Read(world_folder + "/world.yaml"), "old\n");
    const std::string plot = "plot --flight " + Path("flight") + " --estimate " + Gt() + " --out ";
    const std::string text = EarlierFile("notes.png", "my notes\n");
    ExpectRefused(Cli(plot + text + " --force"),
                  {text + ": exists and is not a PNG image; refusing to replace it"});
    EXPECT_EQ(Read(text), "my notes\n");
    const std::string bound = "bound --world " + Path("world") + " --flight " + Path("flight");
    ExpectRefused(Cli(bound + " --force --out " + text), {text, "is not a bound CSV"});
    ExpectRefused(Cli("world --sample 1 --force --out " + world_folder),
                  {world_folder, "not a folder of sampled worlds (no samples.yaml)"});
    // Its own earlier output: refused without --force, replaced with it.
    const std::string png = Path("errors.png");
    ASSERT_EQ(Cli(plot + png).code, 0);
    ExpectRefused(Cli(plot + png), {png + ": " + kExists});
    Write(png, kPng + "stale");
    const CliRun again = Cli(plot + png + " --force");
    ASSERT_EQ(again.code, 0) << again.output;
    EXPECT_NE(Read(png), kPng + "stale");
    const std::string bag = Path("f.bag");
    const std::string exp = "export --flight " + Path("flight") + " --format rosbag --out " + bag;
    ASSERT_EQ(Cli(exp).code, 0);
    ExpectRefused(Cli(exp), {bag + ": " + kExists});
    EXPECT_EQ(Cli(exp + " --force").code, 0);
    const std::string csv = Path("bound.csv");
    ASSERT_EQ(Cli(bound + " --out " + csv).code, 0);
    ExpectRefused(Cli(bound + " --out " + csv), {csv + ": " + kExists});
    EXPECT_EQ(Cli(bound + " --out " + csv + " --force").code, 0);
    // An empty file or folder loses nothing: taken as no output.
    fs::create_directories(dir_ / "empty_dir");
    EXPECT_EQ(Cli(Fly(Path("empty_dir"), "--frames 2")).code, 0);
    EXPECT_TRUE(fs::exists(dir_ / "empty_dir" / "meta.yaml"));
    Write(dir_ / "empty.png", "");
    EXPECT_EQ(Cli(plot + Path("empty.png")).code, 0);
    EXPECT_GT(fs::file_size(dir_ / "empty.png"), 100u);
}

TEST_F(ForceCases, LocalizeAddsAMethodButReplacesAnEstimateOnlyWithForce) {
    localizer::PriorMap map;
    for (int i = 0; i < 50; ++i) map.towers.emplace_back(i, 0.5f * i, 10.0f);
    localizer::SaveMap(map, Path("map"));
    const std::string out = Path("est");
    auto localize = [&](const std::string& method, const std::string& extra) {
        return Cli("localize --map " + Path("map") + " --flight " + Path("flight") + " --method " +
                   method + " --out " + out + extra);
    };
    const CliRun csm = localize("csm", "");
    ASSERT_EQ(csm.code, 0) << csm.output;
    const CliRun imu = localize("imu_csm", "");  // another method: added, nothing replaced
    ASSERT_EQ(imu.code, 0) << imu.output;
    EXPECT_TRUE(fs::exists(out + "/estimate_csm.tum"));
    EXPECT_TRUE(fs::exists(out + "/estimate_imu_csm.tum"));
    Write(out + "/estimate_csm.tum", "0 0 0 0 0 0 0 1\n");
    ExpectRefused(localize("csm", ""), {out + ": " + kExists});
    EXPECT_EQ(Read(out + "/estimate_csm.tum"), "0 0 0 0 0 0 0 1\n");
    const CliRun forced = localize("csm", " --force");
    ASSERT_EQ(forced.code, 0) << forced.output;
    EXPECT_NE(Read(out + "/estimate_csm.tum"), "0 0 0 0 0 0 0 1\n");
    EXPECT_TRUE(fs::exists(out + "/estimate_imu_csm.tum"));
    // A folder that is not a localize output is refused, --force or not.
    const std::string flight_folder = EarlierFolder("a_flight", "meta.yaml");
    ExpectRefused(Cli("localize --map " + Path("map") + " --flight " + Path("flight") +
                      " --method csm --force --out " + flight_folder),
                  {flight_folder, "is not a localize output (no timing.csv)"});
}

TEST_F(ForceCases, DemoReplacesItsOwnEarlierDemoOnly) {
    // Another experiment's report at the demo's --out: refused (the demo replaced it before).
    const std::string other = EarlierFolder(
        "other", "report.json", "{\"schema\": \"spanbench.report/1\", \"name\": \"speeds\"}\n");
    ExpectRefused(Cli("demo --out " + other), {other + ": " + kExists});
    EXPECT_EQ(Read(other + "/notes.txt"), "keep me\n");
    // An earlier demo (a report of the default experiment): the re-run starts (it stages its
    // output beside it) without --force; killed, it leaves the earlier demo as it was.
    fs::create_directories(dir_ / "demo_parent");
    const std::string demo = (dir_ / "demo_parent" / "demo").string();
    fs::create_directories(demo);
    const std::string report =
        "{\"schema\": \"spanbench.report/1\", \"name\": \"default\",\n \"runs\": []}\n";
    Write(fs::path(demo) / "report.json", report);
    KillWhileStaged(demo, "demo --threads 1 --out " + demo);
    EXPECT_EQ(Read(fs::path(demo) / "report.json"), report);
}

}  // namespace
}  // namespace spanbench::bad_input
