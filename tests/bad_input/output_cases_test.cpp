// Safe outputs: a failed or killed re-run (fly, run, merge) leaves the finished output as it was
// and the next start removes its stage; an --out that is a device, a FIFO or a symbolic link is
// exit 3 naming the path, one that would replace an input of the same command exit 2; a
// recording is byte-identical on 1 and 2 threads except timing.yaml (the wall-clock figures).
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cerrno>
#include <cstring>

#include "cli.hpp"

namespace spanbench::bad_input {
namespace {

class OutputCases : public Corpus {};

TEST_F(OutputCases, FailedOrKilledReRunKeepsTheFinishedFlight) {
    const std::string out = CopyFlight("finished");
    const auto before = Files(out);
    // Fails once the flight is known: its faults do not fit the world.
    const fs::path faults = dir_ / "faults.yaml";
    Write(faults, "missing_sections: [{wire: 999, start_m: 0, length_m: 10}]\n");
    const CliRun failed = Cli(Fly(out, "--force --frames 3 --faults " + faults.string()));
    EXPECT_EQ(failed.code, 2) << failed.output;
    EXPECT_EQ(Files(out), before);
    // Killed while recording: the stage is abandoned, the finished flight untouched.
    KillWhileStaged(out, Fly(out, "--force --frames 200"));
    EXPECT_EQ(Files(out), before);
    // A mistyped --out that is someone's directory is refused, not replaced.
    fs::create_directories(dir_ / "notes");
    Write(dir_ / "notes" / "todo.txt", "keep me\n");
    ExpectRefused(Cli(Fly(Path("notes"), "--force --frames 2")),
                  {"notes", "refusing to replace it"});
    EXPECT_EQ(Read(dir_ / "notes" / "todo.txt"), "keep me\n");
}

TEST_F(OutputCases, FailedOrKilledReRunKeepsTheFinishedExperiment) {
    auto experiment = [&](const std::string& name, int frames) {
        Write(dir_ / name,
              "name: rerun\nworld: " + Path("tiny.yaml") +
                  "\nsensor: configs/sensors/vlp16_single.yaml\nmapping_frames: 10\nframes: " +
                  std::to_string(frames) +
                  "\nsnapshot_frame: -1\nmethods: [imu_csm]\nruns:\n  - {name: a}\n");
        return Path(name);
    };
    fs::create_directories(dir_ / "exp");  // its own parent: no other test's stage beside it
    const fs::path out = dir_ / "exp" / "experiment";
    const std::string ok =
        "run --experiment " + experiment("ok.yaml", 2) + " --out " + out.string();
    const CliRun first = Cli(ok);
    ASSERT_EQ(first.code, 0) << first.output;
    const auto before = Files(out);
    ASSERT_TRUE(before.count("report.json"));
    // Fails after the map is built (the run leaves the mapped stretch): nothing changes.
    const CliRun failed =
        Cli("run --experiment " + experiment("far.yaml", 400) + " --force --out " + out.string());
    EXPECT_EQ(failed.code, 2) << failed.output;
    EXPECT_NE(failed.output.find("outside the mapped"), std::string::npos) << failed.output;
    EXPECT_EQ(Files(out), before);
    EXPECT_FALSE(HasPartialSibling(out));
    // Killed while running: the stage is abandoned, the finished experiment untouched.
    KillWhileStaged(out, ok + " --force");
    EXPECT_EQ(Files(out), before);
}

TEST_F(OutputCases, FullDeviceIsExitThreeNamingThePath) {
    const std::string gt = Path("flight") + "/groundtruth.tum";
    const CliRun plot =
        Cli("plot --flight " + Path("flight") + " --estimate " + gt + " --out /dev/full");
    EXPECT_EQ(plot.code, 3) << plot.output;
    EXPECT_NE(plot.output.find("cannot write /dev/full: is a device"), std::string::npos)
        << plot.output;
    EXPECT_EQ(plot.output.find("wrote"), std::string::npos) << plot.output;
    const CliRun render = Cli("render --world " + Path("world") + " --flight " + Path("flight") +
                              " --width 64 --height 48 --supersample 1 --out /dev/full");
    EXPECT_EQ(render.code, 3) << render.output;
    EXPECT_NE(render.output.find("cannot write /dev/full"), std::string::npos) << render.output;
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

// `spanbench ARGS` under a time limit: an output that blocks on a FIFO fails, never hangs.
CliRun Limited(const std::string& args) {
    return Shell("timeout 120 " + std::string(SPANBENCH_CLI) + " " + args);
}

// Exit 3 with one line naming `path` and `why`.
void ExpectOutputFailure(const CliRun& r, const std::string& path, const std::string& why) {
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("cannot write " + path + ": " + why), std::string::npos) << r.output;
    const std::string text = r.output.substr(0, r.output.find_last_not_of('\n') + 1);
    EXPECT_EQ(text.find('\n'), std::string::npos) << "more than one line:\n" << r.output;
}

TEST_F(OutputCases, ExportAndPlotNeverReplaceAFifoOrASymlink) {
    fs::create_directories(dir_ / "special");
    const std::string fifo = Path("special/flight.bag");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Once renamed over (exit 0, the FIFO gone); plot wrote into it and blocked.
    ExpectOutputFailure(
        Limited("export --flight " + Path("flight") + " --format rosbag --out " + fifo), fifo,
        "is a FIFO");
    ExpectOutputFailure(Limited("plot --flight " + Path("flight") + " --estimate " +
                                Path("flight") + "/groundtruth.tum --out " + fifo),
                        fifo, "is a FIFO");
    EXPECT_TRUE(fs::is_fifo(fifo));
    // A symbolic link: neither replaced nor written through.
    Write(dir_ / "special" / "notes.txt", "keep me\n");
    fs::create_symlink(dir_ / "special" / "notes.txt", dir_ / "special" / "link.bag");
    const std::string link = Path("special/link.bag");
    ExpectOutputFailure(
        Limited("export --flight " + Path("flight") + " --format rosbag --out " + link), link,
        "is a symbolic link");
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(Read(dir_ / "special" / "notes.txt"), "keep me\n");
    ExpectOutputFailure(
        Limited("export --flight " + Path("flight") + " --format kitti --out " + fifo), fifo,
        "is a FIFO");
    EXPECT_TRUE(fs::is_fifo(fifo));
    for (const auto& e : fs::directory_iterator(dir_ / "special")) {  // no stage left
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
        EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
    }
}

TEST_F(OutputCases, ExportOntoADeviceNodeIsRefused) {
    if (::geteuid() != 0) {
        GTEST_SKIP() << "not root: mknod cannot make a device node here (the /dev/full case "
                        "covers devices)";
    }
    fs::create_directories(dir_ / "dev");
    const std::string node = Path("dev/full");  // a copy of /dev/full's node (1, 7)
    ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0600, makedev(1, 7)), 0) << std::strerror(errno);
    // As root the bag was renamed over the node: a regular file replaced the device.
    ExpectOutputFailure(
        Limited("export --flight " + Path("flight") + " --format rosbag --out " + node), node,
        "is a device");
    EXPECT_TRUE(fs::is_character_file(node));
    ExpectOutputFailure(Limited("plot --flight " + Path("flight") + " --estimate " +
                                Path("flight") + "/groundtruth.tum --out " + node),
                        node, "is a device");
    EXPECT_TRUE(fs::is_character_file(node));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "dev"), fs::directory_iterator()), 1);
}

TEST_F(OutputCases, AnOutputNeverReplacesAnInputOfTheSameCommand) {
    const std::string f = CopyFlight("own_input");
    const auto before = Files(f);
    // The bag over the flight's own ground truth, its meta.yaml still saying complete.
    ExpectRefused(Cli("export --flight " + f + " --format rosbag --out " + f + "/groundtruth.tum"),
                  {f + "/groundtruth.tum", "is a file of the input --flight " + f});
    ExpectRefused(Cli("export --flight " + f + " --format kitti --out " + f),
                  {f, "is the input --flight"});
    const std::string gt = f + "/groundtruth.tum";
    ExpectRefused(Cli("plot --flight " + f + " --estimate " + gt + " --out " + gt),
                  {gt, "is a file of the input --flight"});
    ExpectRefused(Cli("plot --flight " + Path("flight") + " --estimate " + gt + " --out " + gt),
                  {gt, "is the input --estimate"});
    ExpectRefused(
        Cli("render --world " + Path("world") + " --flight " + f + " --out " + f + "/meta.yaml"),
        {f + "/meta.yaml", "is a file of the input --flight"});
    ExpectRefused(Cli("localize --map " + Path("some_map") + " --flight " + f +
                      " --method csm --out " + Path("")),
                  {"holds the input --map " + Path("some_map")});
    EXPECT_EQ(Files(f), before);
    for (const auto& e : fs::directory_iterator(f)) {
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    }
    // A new file inside an input folder replaces nothing: still written.
    const CliRun bag = Cli("export --flight " + f + " --format rosbag --out " + f + "/flight.bag");
    EXPECT_EQ(bag.code, 0) << bag.output;
    EXPECT_TRUE(fs::is_regular_file(f + "/flight.bag"));
}

TEST_F(OutputCases, StagesOfKilledRunsAreRemovedByTheNextStart) {
    fs::create_directories(dir_ / "stale");
    const fs::path out = dir_ / "stale" / "flight";
    KillWhileStaged(out, Fly(out.string(), "--frames 200"));
    ASSERT_TRUE(HasPartialSibling(out));  // the killed run's stage (≈ 7 MB for a real flight)
    // A file stage of a process that is gone: a child that has exited.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    const fs::path stale_png = dir_ / "stale" / ("errors.png.tmp-" + std::to_string(child));
    Write(stale_png, "half a png");
    const CliRun fly = Cli(Fly(out.string(), "--frames 2"));
    ASSERT_EQ(fly.code, 0) << fly.output;
    EXPECT_FALSE(HasPartialSibling(out));
    const CliRun plot = Cli("plot --flight " + out.string() + " --estimate " + out.string() +
                            "/groundtruth.tum --out " + (dir_ / "stale" / "errors.png").string());
    ASSERT_EQ(plot.code, 0) << plot.output;
    EXPECT_FALSE(fs::exists(stale_png));
    EXPECT_TRUE(fs::is_regular_file(dir_ / "stale" / "errors.png"));
}

TEST_F(OutputCases, CleanRemovesTheStagesOfInterruptedRunsOnDemand) {
    fs::create_directories(dir_ / "clean" / "deep");
    const fs::path out = dir_ / "clean" / "deep" / "flight";
    KillWhileStaged(out, Fly(out.string(), "--frames 200"));
    ASSERT_TRUE(HasPartialSibling(out));
    const pid_t child = ::fork();  // a process id that no longer runs
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    const fs::path dead = dir_ / "clean" / ("est.png.tmp-" + std::to_string(child));
    const fs::path live = dir_ / "clean" / ("est.png.tmp-" + std::to_string(::getpid()));
    Write(dead, "half a png");
    Write(live, "being written");
    Write(dir_ / "clean" / "notes.tmp-draft", "not a stage");
    const std::string clean = "clean " + (dir_ / "clean").string();
    const CliRun listed = Cli(clean + " --dry-run");
    EXPECT_EQ(listed.code, 0) << listed.output;
    EXPECT_NE(listed.output.find("stale " + dead.string()), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("found 2 stale stage(s)"), std::string::npos) << listed.output;
    EXPECT_TRUE(HasPartialSibling(out));
    const CliRun r = Cli(clean);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("removed 2 stale stage(s)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 of running processes kept"), std::string::npos) << r.output;
    EXPECT_FALSE(HasPartialSibling(out));
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(dir_ / "clean" / "notes.tmp-draft"));
    ExpectRefused(Cli("clean " + Path("nowhere")), {Path("nowhere"), "not a directory"});
}

TEST_F(OutputCases, MergeIsStagedAndCopiesOnlyCompleteRunsFromInsideItsShards) {
    fs::create_directories(dir_ / "merge");
    const fs::path d = dir_ / "merge";
    Write(d / "two.yaml", "name: two\nworld: " + Path("tiny.yaml") +
                              "\nsensor: configs/sensors/vlp16_single.yaml\nmapping_frames: 10"
                              "\nframes: 2\nsnapshot_frame: -1\nmethods: [imu_csm]\nruns:\n"
                              "  - {name: a}\n  - {name: b, seed: 2}\n");
    for (const char* k : {"1", "2"}) {
        const CliRun r = Cli("run --experiment " + (d / "two.yaml").string() + " --shard " + k +
                             "/2 --out " + (d / ("shard" + std::string(k))).string());
        ASSERT_EQ(r.code, 0) << r.output;
    }
    const std::string shards = (d / "shard1").string() + " " + (d / "shard2").string();
    // A user's folder: once written into (run folders, report.json beside the notes).
    fs::create_directories(d / "notes");
    Write(d / "notes" / "todo.txt", "keep me\n");
    ExpectRefused(Cli("merge " + shards + " --out " + (d / "notes").string()),
                  {(d / "notes").string(), "refusing to replace it"});
    EXPECT_EQ(Files(d / "notes").size(), 1u);
    EXPECT_EQ(Read(d / "notes" / "todo.txt"), "keep me\n");
    // The folder that holds the shards would be replaced with them in it.
    ExpectRefused(Cli("merge " + shards + " --out " + d.string()), {"holds the input argument"});
    // A run.json whose world escapes its shard (copied from outside --out before), and a run
    // folder without its estimate (merged as if complete before).
    auto broken = [&](const std::string& name, const std::string& from, const std::string& to) {
        fs::copy(d / "shard2", d / name, fs::copy_options::recursive);
        const fs::path json = d / name / "b" / "run.json";
        std::string text = Read(json);
        if (!from.empty()) text.replace(text.find(from), from.size(), to);
        Write(json, text);
        return (d / "shard1").string() + " " + (d / name).string();
    };
    const std::string escaping =
        broken("escape", "\"world_dir\": \"world\"", "\"world_dir\": \"../../x\"");
    ExpectRefused(Cli("merge " + escaping + " --out " + (d / "m_escape").string()),
                  {"b/run.json: world_dir '../../x' is not a folder inside its shard"});
    const std::string incomplete = broken("incomplete", "", "");
    fs::remove(d / "incomplete" / "b" / "estimate_imu_csm.tum");
    ExpectRefused(Cli("merge " + incomplete + " --out " + (d / "m_incomplete").string()),
                  {"incomplete/b: an incomplete run folder (no estimate_imu_csm.tum)"});
    ExpectNothingLeft(d / "m_escape");
    ExpectNothingLeft(d / "m_incomplete");
    const CliRun ok = Cli("merge " + shards + " --out " + (d / "merged").string());
    ASSERT_EQ(ok.code, 0) << ok.output;
    EXPECT_TRUE(fs::is_regular_file(d / "merged" / "report.json"));
    EXPECT_TRUE(fs::is_regular_file(d / "merged" / "a" / "run.json"));
    EXPECT_FALSE(HasPartialSibling(d / "merged"));
}

TEST_F(OutputCases, RecordingIsByteIdenticalOnOneAndTwoThreads) {
    auto fly = [&](const std::string& out, int threads) {
        return Cli("fly --world " + (shared_ / "world").string() +
                   " --flight configs/flights/inspect.yaml --frames 3 --out " + Path(out) +
                   " --threads " + std::to_string(threads));
    };
    const CliRun one = fly("t1", 1), two = fly("t2", 2);
    ASSERT_EQ(one.code, 0) << one.output;
    ASSERT_EQ(two.code, 0) << two.output;
    auto a = Files(dir_ / "t1");
    auto b = Files(dir_ / "t2");
    ASSERT_TRUE(a.count("timing.yaml") && b.count("timing.yaml"));
    EXPECT_NE(a["timing.yaml"].find("threads: 1"), std::string::npos);
    a.erase("timing.yaml");
    b.erase("timing.yaml");
    ASSERT_TRUE(a.count("meta.yaml"));
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [name, bytes] : a) EXPECT_TRUE(b[name] == bytes) << name << " differs";
}

}  // namespace
}  // namespace spanbench::bad_input
