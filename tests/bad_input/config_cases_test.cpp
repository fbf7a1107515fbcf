// Bad configs and command lines (one case per loader and per class of error): exit
// 2 with one line naming file, line and key (or the option), and nothing complete left.
#include <algorithm>
#include <chrono>

#include "cli.hpp"

namespace spanbench::bad_input {
namespace {

class ConfigCases : public Corpus {};

std::string Recipe(const std::string& extra) {
    return "name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
           "trees: {count: 0}\n" +
           extra;
}

TEST_F(ConfigCases, WorldRecipeNumbersAndBounds) {
    const fs::path cfg = dir_ / "r.yaml", out = dir_ / "w_bad";
    Write(cfg, Recipe("heading_deg: .nan\nterrain: {cell_m: 8, margin_m: 40}\n"));
    ExpectRefused(Cli("world --config " + cfg.string() + " --out " + out.string()),
                  {cfg.string() + ":6: heading_deg", "finite"});
    Write(cfg, Recipe("terrain: {cell_m: 8, margin_m: 1e5}\n"));
    ExpectRefused(Cli("world --config " + cfg.string() + " --out " + out.string()),
                  {cfg.string() + ":6: terrain.margin_m", "5000"});
    // The node bound of a long corridor at a fine cell, with the figures in the message.
    Write(cfg,
          "name: big\ntowers: 200\nspan_m: 2000\nturns: [{tower: 50, angle_deg: 40}]\n"
          "terrain: {cell_m: 2, margin_m: 5000}\n");
    ExpectRefused(Cli("world --config " + cfg.string() + " --out " + out.string()),
                  {"terrain:", "node bound", "cell_m"});
    Write(cfg, Recipe("name: twice\n"));
    ExpectRefused(Cli("world --config " + cfg.string() + " --out " + out.string()),
                  {cfg.string() + ":6: name", "duplicate key (first at line 1)"});
    Write(cfg, "name: \"bad \xff\xfe\"\ntowers: 3\nspan_m: 150\n");
    ExpectRefused(Cli("world --config " + cfg.string() + " --out " + out.string()),
                  {cfg.string() + ":1: name", "UTF-8"});
    ExpectNothingLeft(out);
    // A directory given as a config.
    ExpectRefused(Cli("world --config " + dir_.string() + " --out " + out.string()),
                  {dir_.string(), "is a directory"});
}

TEST_F(ConfigCases, FlightSensorAndImuLoaders) {
    const fs::path cfg = dir_ / "f.yaml", out = dir_ / "f_bad";
    auto fly = [&](const std::string& extra) {
        return Cli("fly --world " + Path("world") + " --out " + out.string() + " " + extra);
    };
    Write(cfg, "name: x\npattern: inspection\nspeed_kmh: 20\nspeed_kmh: 45\n");
    ExpectRefused(fly("--flight " + cfg.string()), {cfg.string() + ":4: speed_kmh", "duplicate"});
    Write(cfg, "name: x\nlead_m: 1e9\n");
    ExpectRefused(fly("--flight " + cfg.string()), {cfg.string() + ":2: lead_m", "10000"});
    Write(cfg, "T_body_lidar: {translation_m: [0, .nan, 0]}\n");
    ExpectRefused(fly("--flight configs/flights/inspect.yaml --sensor " + cfg.string()),
                  {cfg.string() + ":1: T_body_lidar.translation_m", "finite"});
    Write(cfg, "T_body_imu: {rpy_deg: [0, 0, .inf]}\n");
    ExpectRefused(fly("--flight configs/flights/inspect.yaml --imu " + cfg.string()),
                  {cfg.string() + ":1: T_body_imu.rpy_deg", "finite"});
    Write(cfg, "dropout_rate: 2\n");
    ExpectRefused(fly("--flight configs/flights/inspect.yaml --faults " + cfg.string()),
                  {cfg.string() + ":1: dropout_rate"});
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, EmptyFlightSensorImuAndRecipeFilesAreNotAllDefaults) {
    const fs::path empty = dir_ / "empty.yaml", out = dir_ / "e_bad";
    Write(empty, "# nothing set yet\n");
    const std::string fly = "fly --world " + Path("world") + " --out " + out.string() + " ";
    for (const std::string& option :
         {std::string("--flight ") + empty.string(),
          "--flight configs/flights/inspect.yaml --sensor " + empty.string(),
          "--flight configs/flights/inspect.yaml --imu " + empty.string(),
          "--flight configs/flights/inspect.yaml --conditions " + empty.string()}) {
        ExpectRefused(Cli(fly + option), {empty.string() + ":1: empty file"});
    }
    Write(empty, "");
    ExpectRefused(Cli("world --config " + empty.string() + " --out " + out.string()),
                  {empty.string() + ":1: empty file"});
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, AliasBombAndDeepNestingAreRefusedAtOnce) {
    // 1 KB, ten levels of ten aliases each of the level before: 10^10 nodes to walk.
    std::string bomb = "name: x\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 10; ++i) {
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
        bomb += "]\n";
    }
    const fs::path cfg = dir_ / "bomb.yaml", out = dir_ / "b_bad";
    Write(cfg, bomb);
    const auto t0 = std::chrono::steady_clock::now();
    // Under a time limit: the duplicate-key walk of before never ended.
    const CliRun r = Shell("timeout 60 " + std::string(SPANBENCH_CLI) + " fly --world " +
                           Path("world") + " --flight " + cfg.string() + " --out " + out.string());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ExpectRefused(r, {cfg.string() + ":7: a5[7]", "1000000 YAML nodes"});
    EXPECT_LT(s, 10.0);  // the refusal itself takes microseconds (common_test times it)
    Write(cfg, "name: x\nlead_m: " + std::string(20000, '[') + std::string(20000, ']') + "\n");
    ExpectRefused(Cli("fly --world " + Path("world") + " --flight " + cfg.string() + " --out " +
                      out.string()),
                  {cfg.string() + ":2: lead_m", "nested 65 levels deep; at most 64"});
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, AMapWithoutAWireIsRefused) {
    // Three frames of the mapping flight see no conductor: a 0-wire map exited 0.
    const fs::path out = dir_ / "map_3";
    ExpectRefused(Cli("map --world " + Path("world") + " --frames 3 --out " + out.string()),
                  {"the map holds no wire (3 frames aggregated, --frames 3)"});
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, ASnapshotFrameBeyondTheRunIsRefused) {
    // Drawn at the run's last frame before, whatever was written.
    auto experiment = [&](const std::string& name, const std::string& frames) {
        Write(dir_ / name, "name: snap\nworld: " + Path("tiny.yaml") +
                               "\nsensor: configs/sensors/vlp16_single.yaml\nmapping_frames: 10\n" +
                               frames + "snapshot_frame: 100000\nmethods: [imu_csm]\nruns:\n" +
                               "  - {name: a}\n");
        return (dir_ / name).string();
    };
    const fs::path out = dir_ / "snap";
    // Frames written: refused before anything runs.
    const std::string written = experiment("snap_40.yaml", "frames: 40\n");
    ExpectRefused(Cli("run " + written + " --out " + out.string()),
                  {written + ":6: snapshot_frame", "below the 40 frames of run 'a'"});
    // The whole flight (frames -1): refused once the run's flight is planned.
    const std::string whole = experiment("snap_all.yaml", "");
    const CliRun r = Cli("run " + whole + " --out " + out.string());  // after "[run] ..."
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("error: " + whole +
                            ":5: snapshot_frame: out of range: must be -1 "
                            "(no snapshot) or below the "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(" frames of run 'a'\n"), std::string::npos) << r.output;
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, APythonMethodTheModuleCannotImportIsRefused) {
    const fs::path exp = dir_ / "python.yaml", out = dir_ / "python_out";
    auto write = [&](const std::string& methods) {
        Write(exp, "name: py\nworld: " + Path("tiny.yaml") +
                       "\nsensor: configs/sensors/vlp16_single.yaml\nmapping_frames: 10\n"
                       "runs:\n  - {name: a}\nmethods:\n  - imu_csm\n" +
                       methods);
    };
    write("  - python:my_methods.Mine\n");
    // Through the Python module, which cannot import it (or, built without the module, refused
    // as a Python method): exit 2 naming the entry either way.
    ExpectRefused(Cli("run " + exp.string() + " --out " + out.string()),
                  {exp.string() + ":9: methods", "my_methods"});
    write("  - python:my_methods..Mine\n");
    ExpectRefused(Cli("run " + exp.string() + " --out " + out.string()),
                  {exp.string() + ":9: methods[1]: expected python:module.Class"});
    write("  - {name: mine, method: python:my.Mine, set: {gain: 2}}\n");
    ExpectRefused(Cli("run " + exp.string() + " --out " + out.string()),
                  {exp.string() + ":9: methods[1].set", "absent for a Python method"});
    ExpectNothingLeft(out);
}

TEST_F(ConfigCases, HelpStatesTheExitCodeContract) {
    const CliRun r = Cli("--help");
    EXPECT_EQ(r.code, 0) << r.output;
    for (const char* line : {"exit codes:", "  2  bad input", "  3  an output or I/O failure",
                             "  1  a bug (\"internal error\")"}) {
        EXPECT_NE(r.output.find(line), std::string::npos) << line << " not in:\n" << r.output;
    }
}

TEST_F(ConfigCases, VersionIsTheProjects) {
    const CliRun r = Cli("--version");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.rfind("spanbench ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '.'), 2) << r.output;  // x.y.z
}

TEST_F(ConfigCases, MethodParametersThatBreakTheMethod) {
    // A map whose box needs more NDT cells at 0.06 m than PCL's 32-bit index holds.
    const fs::path map = dir_ / "map";
    fs::create_directories(map);
    Write(map / "towers.pcd",
          "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
          "POINTS 2\nDATA ascii\n0 -40 0\n300 40 40\n");
    Write(map / "map.yaml",
          "schema: spanbench.map/1\ncontent: paper\nvoxel_m: 0.5\ntowers: towers.pcd\n"
          "tower_points: 2\ntower_boxes: []\nwires: []\n");
    const fs::path cfg = dir_ / "m.yaml", out = dir_ / "est_bad";
    auto localize = [&](const std::string& method, const std::string& yaml) {
        Write(cfg, yaml);
        return Cli("localize --map " + map.string() + " --flight " + Path("flight") + " --method " +
                   method + " --config " + cfg.string() + " --out " + out.string());
    };
    ExpectRefused(localize("csm", "csm:\n  yaw_step_deg: 1e-9\n"),
                  {cfg.string() + ":2: csm.yaw_step_deg", "window_yaw_deg / 3600"});
    ExpectRefused(localize("gicp", "gicp:\n  k_correspondences: 1000000\n"),
                  {cfg.string() + ":2: gicp.k_correspondences", "[5, 100]"});
    ExpectRefused(localize("ndt", "ndt:\n  resolution_m: 0.06\n"),
                  {cfg.string() + ":2: ndt.resolution_m", "2^31", "use >="});
    ExpectNothingLeft(out);
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(ConfigCases, CommandLines) {
    const std::string world = "world --config " + Path("tiny.yaml") + " --out " + Path("w_cli");
    ExpectRefused(Cli(world + " stray"), {"unexpected argument 'stray'"});
    ExpectRefused(Cli(world + " --seed -1"), {"--seed", "non-negative"});
    ExpectRefused(Cli(world + " --out " + Path("other")), {"--out", "more than once"});
    ExpectRefused(Cli(world + " --colour red"), {"unknown option --colour"});
    ExpectRefused(Cli(Fly(Path("f_cli"), "--frames 0")), {"--frames", "[1, "});
    ExpectRefused(Cli(Fly(Path("f_cli"), "--threads 0")), {"--threads", "[1, 256]"});
    ExpectRefused(Cli(Fly(Path("f_cli"), "--threads -1")), {"--threads"});
    ExpectRefused(Cli("render --world " + Path("world") + " --flight " + Path("flight") +
                      " --fov-deg 0 --out " + Path("x.png")),
                  {"--fov-deg", "[1, 170]"});
    ExpectRefused(Cli("plot --flight " + Path("flight") + " --estimate " + Path("flight") +
                      "/groundtruth.tum" + " --width nan --out " + Path("x.png")),
                  {"--width"});
    ExpectNothingLeft(dir_ / "w_cli");
    ExpectNothingLeft(dir_ / "f_cli");
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace spanbench::bad_input
