// The strict data readers in process, also under ASan/UBSan: truncated, lying, empty, text and
// directory PCDs, TUM, imu.csv, map.yaml + towers.pcd and world.yaml + world.ply are
// io::DataError or config::ConfigError naming the file, never a crash or an allocation the
// file cannot back; StagedDir and checked writes keep finished outputs and never replace a
// device, a FIFO, a symbolic link or an input, and remove the stages of killed processes.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/pcd_reader.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/sim/tum.hpp"
#include "spanbench/worlds/generator.hpp"
#include "spanbench/worlds/recipe.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench {
namespace {

namespace fs = std::filesystem;

class DataReaders : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("spanbench_data_readers_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string P(const std::string& name) const { return (dir_ / name).string(); }
    void Put(const std::string& name, const std::string& bytes) const {
        std::ofstream(P(name), std::ios::binary) << bytes;
    }
    static std::string Get(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
    fs::path dir_;
};

// The message of the DataError `f` throws ("" when it does not throw one).
template <class F>
std::string DataErrorOf(F&& f) {
    try {
        f();
    } catch (const io::DataError& e) {
        return e.what();
    }
    return "";
}

std::vector<sim::ScanPoint> SomePoints() {
    std::vector<sim::ScanPoint> pts;
    for (int i = 0; i < 50; ++i) {
        pts.push_back({0.5f * i, -1.25f * i, 3.0f + i, 0.01f * i,
                       static_cast<std::uint16_t>(i % 16), 1e-4f * i,
                       static_cast<std::uint16_t>(i % 7)});
    }
    return pts;
}

TEST_F(DataReaders, TruncatedAndLyingPcdAreDataErrors) {
    sim::WritePcd(P("s.pcd"), SomePoints());
    const std::string good = Get(P("s.pcd"));
    auto error = [&](const std::string& bytes) {
        Put("x.pcd", bytes);
        return DataErrorOf([&] { sim::ReadPcd(P("x.pcd")); });
    };
    EXPECT_NE(error(good.substr(0, good.size() - 5)).find("truncated"), std::string::npos);
    std::string lying = good;
    lying.replace(lying.find("WIDTH 50"), 8, "WIDTH 999999999");
    lying.replace(lying.find("POINTS 50"), 9, "POINTS 999999999");
    EXPECT_NE(error(lying).find("truncated"), std::string::npos);  // before allocating 24 GB
    EXPECT_NE(error(good + "xx").find("bytes after"), std::string::npos);
    EXPECT_NE(error("").find("no DATA"), std::string::npos);
    EXPECT_NE(error("hello, this is text\n").find("not a PCD header line"), std::string::npos);
    std::string types = good;
    types.replace(types.find("TYPE F F F F U F U"), 18, "TYPE F F F F Q F U");
    EXPECT_NE(error(types).find("field 'ring'"), std::string::npos);
    std::string sizes = good;
    sizes.replace(sizes.find("SIZE 4 4 4 4 2 4 2"), 18, "SIZE 4 4 4 4 2 4");
    EXPECT_NE(error(sizes).find("as many entries"), std::string::npos);
    fs::create_directories(dir_ / "d.pcd");
    EXPECT_NE(DataErrorOf([&] { sim::ReadPcd(P("d.pcd")); }).find("is a directory"),
              std::string::npos);
    Put("nan.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\n"
        "DATA ascii\n1 2 3\nnan 1 1\n");
    EXPECT_NE(DataErrorOf([&] { localizer::ReadPcdXyz(P("nan.pcd")); }).find("1: x is not finite"),
              std::string::npos);
    // binary_compressed sizes that do not match the file or the header.
    const std::string head =
        "FIELDS x y z intensity ring time label\nSIZE 4 4 4 4 2 4 2\nTYPE F F F F U F U\n"
        "WIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA binary_compressed\n";
    std::string sz(8, '\0');
    const std::uint32_t packed = 4, unpacked = 2400;
    std::memcpy(&sz[0], &packed, 4), std::memcpy(&sz[4], &unpacked, 4);
    EXPECT_NE(error(head + sz + "ab").find("truncated: compressed size"), std::string::npos);
    EXPECT_NE(error(head + sz + "abcdef").find("data after the compressed"), std::string::npos);
    EXPECT_NE(error(head + sz + "abcd").find("cannot come from"), std::string::npos);
}

TEST_F(DataReaders, TowersPcdNamesTheMapKey) {
    Put("towers.pcd",
        "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 0\nPOINTS 0\nDATA binary\n");
    EXPECT_NE(DataErrorOf([&] { localizer::ReadPcdXyz(P("towers.pcd")); }).find("no field 'z'"),
              std::string::npos);
}

TEST_F(DataReaders, TumRefusesColumnsQuaternionsAndOrder) {
    const std::string ok = "0.1 1 2 3 0 0 0 1\n0.2 1 2 3 0 0 0.6 0.8\n";
    EXPECT_EQ(io::ParseTum(ok, "e.tum").size(), 2u);
    auto error = [](const std::string& text) {
        return DataErrorOf([&] { io::ParseTum(text, "e.tum"); });
    };
    EXPECT_NE(error("0.1 1 2 3 0 0 0 1 4 5 6\n").find("e.tum:1: 11 columns"), std::string::npos);
    EXPECT_NE(error(ok + "0.3 1 2 3 0 0 0 0\n").find("e.tum:3: quaternion norm"),
              std::string::npos);
    EXPECT_NE(error(ok + "0.15 1 2 3 0 0 0 1\n").find("e.tum:3: time stamp"), std::string::npos);
    EXPECT_NE(error("0.1 nan 2 3 0 0 0 1\n").find("e.tum:1: column 2"), std::string::npos);
    EXPECT_NE(error("# only a comment\n").find("no poses"), std::string::npos);
    fs::create_directories(dir_ / "d.tum");
    EXPECT_NE(DataErrorOf([&] { io::ReadTum(P("d.tum")); }).find("is a directory"),
              std::string::npos);
}

TEST_F(DataReaders, ImuCsvRefusesHeaderColumnsAndOrder) {
    const std::string h = "t,gx,gy,gz,ax,ay,az\n";
    const std::string l1 = "0.005,0,0,0,0,0,9.8\n", l2 = "0.010,0,0,0,0,0,9.8\n";
    EXPECT_EQ(sim::ParseImuCsv(h + l1 + l2, "imu.csv").size(), 2u);
    auto error = [](const std::string& text) {
        return DataErrorOf([&] { sim::ParseImuCsv(text, "imu.csv"); });
    };
    EXPECT_NE(error(l1 + l2).find("imu.csv:1: expected the header"), std::string::npos);
    EXPECT_NE(error(h + l2 + l1).find("imu.csv:3: t 0.005"), std::string::npos);
    EXPECT_NE(error(h).find("no IMU samples"), std::string::npos);
    EXPECT_NE(error(h + "0.005,0,0,0,0,9.8\n").find("imu.csv:2: expected 7"), std::string::npos);
    EXPECT_NE(error(h + "0.005,0,0,0,0,0,9.8,1\n").find("imu.csv:2: expected 7"),
              std::string::npos);
    EXPECT_NE(error(h + "0.005,0,inf,0,0,0,9.8\n").find("column 3"), std::string::npos);
}

TEST_F(DataReaders, StagedDirKeepsTheOldOutputUntilCommit) {
    const fs::path out = dir_ / "out";
    fs::create_directories(out);
    Put("out/meta.yaml", "old\n");
    {
        io::StagedDir stage(out.string(), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new\n";
        // destroyed without Commit(): a failed run
    }
    EXPECT_EQ(Get((out / "meta.yaml").string()), "old\n");
    {
        io::StagedDir stage(out.string(), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new\n";
        stage.Commit();
    }
    EXPECT_EQ(Get((out / "meta.yaml").string()), "new\n");
    for (const auto& e : fs::directory_iterator(dir_)) {
        EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos);
    }
    Put("mine.txt", "user data\n");  // not a spanbench output: never replaced
    fs::create_directories(dir_ / "home");
    Put("home/notes.txt", "keep\n");
    EXPECT_NE(DataErrorOf([&] {
                  io::StagedDir s((dir_ / "home").string(), "meta.yaml");
              }).find("refusing to replace it"),
              std::string::npos);
    EXPECT_EQ(Get(P("home/notes.txt")), "keep\n");
}

TEST_F(DataReaders, WritesToAFullDeviceFailNamingThePath) {
    try {
        io::WriteTextAtomically("/dev/full", std::string(1 << 16, 'x'));
        FAIL() << "no error writing /dev/full";
    } catch (const io::WriteError& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));  // refused, never renamed over
}

// The message of the WriteError `f` throws ("" when it does not throw one).
template <class F>
std::string WriteErrorOf(F&& f) {
    try {
        f();
    } catch (const io::WriteError& e) {
        return e.what();
    }
    return "";
}

TEST_F(DataReaders, OutputsNeverReplaceOrWriteThroughAFifoOrASymlink) {
    // A FIFO: once written in place (blocking without a reader), or renamed over.
    ASSERT_EQ(::mkfifo(P("fifo").c_str(), 0600), 0);
    const std::string fifo = WriteErrorOf([&] { io::WriteTextAtomically(P("fifo"), "x\n"); });
    EXPECT_NE(fifo.find(P("fifo") + ": is a FIFO"), std::string::npos) << fifo;
    EXPECT_TRUE(fs::is_fifo(P("fifo")));
    EXPECT_NE(WriteErrorOf([&] { io::StagedDir s(P("fifo"), "meta.yaml"); }).find("is a FIFO"),
              std::string::npos);
    EXPECT_TRUE(fs::is_fifo(P("fifo")));
    // A symbolic link, to a file and to an output folder: neither the link nor its target is
    // replaced.
    Put("target.txt", "keep\n");
    fs::create_symlink(P("target.txt"), P("link.txt"));
    const std::string link = WriteErrorOf([&] { io::WriteTextAtomically(P("link.txt"), "new\n"); });
    EXPECT_NE(link.find(P("link.txt") + ": is a symbolic link"), std::string::npos) << link;
    EXPECT_TRUE(fs::is_symlink(P("link.txt")));
    EXPECT_EQ(Get(P("target.txt")), "keep\n");
    fs::create_directories(dir_ / "real");
    Put("real/meta.yaml", "old\n");
    fs::create_directory_symlink(dir_ / "real", dir_ / "linked");
    EXPECT_NE(WriteErrorOf([&] {
                  io::StagedDir s(P("linked"), "meta.yaml");
                  s.Commit();
              }).find("is a symbolic link"),
              std::string::npos);
    EXPECT_TRUE(fs::is_symlink(P("linked")));
    EXPECT_EQ(Get(P("real/meta.yaml")), "old\n");
    // A regular file is still replaced, and a new one written.
    Put("plain.txt", "old\n");
    io::WriteTextAtomically(P("plain.txt"), "new\n");
    io::WriteTextAtomically(P("fresh.txt"), "new\n");
    EXPECT_EQ(Get(P("plain.txt")), "new\n");
    EXPECT_EQ(Get(P("fresh.txt")), "new\n");
}

TEST_F(DataReaders, ADeviceNodeIsNeverReplaced) {
    if (::geteuid() != 0) {
        GTEST_SKIP() << "not root: mknod cannot make a device node here (the /dev/full check "
                        "above still runs)";
    }
    // A copy of /dev/null's node (1, 3) in the scratch folder: as root, the old rename turned
    // such a node into a regular file.
    ASSERT_EQ(::mknod(P("null").c_str(), S_IFCHR | 0600, makedev(1, 3)), 0) << std::strerror(errno);
    const std::string e = WriteErrorOf([&] { io::WriteTextAtomically(P("null"), "x\n"); });
    EXPECT_NE(e.find(P("null") + ": is a device"), std::string::npos) << e;
    EXPECT_TRUE(fs::is_character_file(P("null")));
    EXPECT_NE(WriteErrorOf([&] { io::StagedDir s(P("null"), "meta.yaml"); }).find("is a device"),
              std::string::npos);
    EXPECT_TRUE(fs::is_character_file(P("null")));
    for (const auto& entry : fs::directory_iterator(dir_)) {  // no stage left beside it
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
    }
}

TEST_F(DataReaders, StagesOfDeadProcessesAreRemovedAtTheNextStart) {
    // A process id that no longer runs: a child that has exited and been reaped.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) ::_exit(0);
    ASSERT_EQ(::waitpid(child, nullptr, 0), child);
    const std::string dead = std::to_string(child), live = std::to_string(::getppid());
    fs::create_directories(dir_ / (".out.partial-" + dead) / "scans");
    Put(".out.partial-" + dead + "/scans/000000.pcd", "junk");
    fs::create_directories(dir_ / (".out.partial-" + live));    // its process still runs
    fs::create_directories(dir_ / (".other.partial-" + dead));  // another output's
    Put("est.tum.tmp-" + dead, "junk");
    Put("est.tum.tmp-" + live, "junk");
    Put("clip.avi.tmp-" + dead + ".avi", "junk");
    {
        io::StagedDir stage(P("out"), "meta.yaml");
        std::ofstream(stage.path() + "/meta.yaml") << "new\n";
        stage.Commit();
    }
    io::WriteTextAtomically(P("est.tum"), "new\n");
    EXPECT_EQ(io::FileStage(P("clip.avi"), ".avi"),
              P("clip.avi") + ".tmp-" + std::to_string(::getpid()) + ".avi");
    EXPECT_FALSE(fs::exists(dir_ / (".out.partial-" + dead)));
    EXPECT_TRUE(fs::exists(dir_ / (".out.partial-" + live)));
    EXPECT_TRUE(fs::exists(dir_ / (".other.partial-" + dead)));
    EXPECT_FALSE(fs::exists(P("est.tum.tmp-" + dead)));
    EXPECT_TRUE(fs::exists(P("est.tum.tmp-" + live)));
    EXPECT_FALSE(fs::exists(P("clip.avi.tmp-" + dead + ".avi")));
    EXPECT_EQ(Get(P("out/meta.yaml")), "new\n");
    EXPECT_EQ(Get(P("est.tum")), "new\n");
    // Inside a stage this process builds, nothing is looked for (a recording writes thousands
    // of files into one): only its own files are there.
    io::StagedDir own(P("own"), "meta.yaml");
    std::ofstream(own.path() + "/scan.pcd.tmp-" + dead) << "left alone";
    io::WriteTextAtomically(own.path() + "/scan.pcd", "new\n");
    EXPECT_TRUE(fs::exists(own.path() + "/scan.pcd.tmp-" + dead));
}

TEST_F(DataReaders, AnOutputNeverReplacesAnInputOfTheSameCommand) {
    fs::create_directories(dir_ / "flight" / "scans");
    Put("flight/groundtruth.tum", "gt\n");
    const std::string flight = P("flight");
    auto refused = [&](const std::string& out, const std::string& input) {
        return DataErrorOf([&] { io::RequireNotInput(out, input, "--flight"); });
    };
    const std::string gt = refused(flight + "/groundtruth.tum", flight);
    EXPECT_NE(gt.find(flight + "/groundtruth.tum: is a file of the input --flight " + flight),
              std::string::npos)
        << gt;
    EXPECT_NE(refused(flight + "/../flight/./groundtruth.tum", flight).find("is a file of"),
              std::string::npos);
    EXPECT_NE(refused(flight, flight + "/").find(": is the input"), std::string::npos);
    EXPECT_NE(refused(P(""), flight).find(": holds the input"), std::string::npos);
    EXPECT_NE(refused(flight + "/groundtruth.tum", flight + "/groundtruth.tum").find("is the"),
              std::string::npos);
    fs::create_directory_symlink(dir_ / "flight", dir_ / "alias");  // the same folder
    EXPECT_NE(refused(P("alias/groundtruth.tum"), flight).find("is a file of"), std::string::npos);
    // New files beside or inside an input, and sub-folders (their own outputs), are fine.
    EXPECT_EQ(refused(flight + "/flight.bag", flight), "");
    EXPECT_EQ(refused(flight + "/scans", flight), "");
    EXPECT_EQ(refused(P("flight.bag"), flight), "");
    EXPECT_EQ(refused(P("flight2"), flight), "");
    EXPECT_EQ(Get(P("flight/groundtruth.tum")), "gt\n");
}

localizer::PriorMap SomeMap() {
    localizer::PriorMap m;
    m.voxel_m = 0.5;
    m.towers = {{0, 0, 0}, {1, 2, 3}, {-4, 5, 60}};
    m.tower_boxes.push_back({{-1, -1, 0}, {1, 1, 40}});
    localizer::WireModel w;
    w.coefficients = {20.0, 0.5, -3.0};
    w.end_a = {0, -75, 20};
    w.end_b = {10, 75, 21};
    w.curve_a = {-75, 20};
    w.curve_b = {75, 21};
    w.fit_error_m = 0.01;
    m.wires.push_back(w);
    return m;
}

// The ConfigError message LoadMap throws for `dir` ("" when it loads).
std::string MapErrorOf(const std::string& dir) {
    try {
        localizer::LoadMap(dir);
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST_F(DataReaders, MapYamlRoundTripsAndRefusesWhatDoesNotAgree) {
    localizer::SaveMap(SomeMap(), P("map"));
    const localizer::PriorMap back = localizer::LoadMap(P("map"));
    ASSERT_EQ(back.wires.size(), 1u);
    EXPECT_EQ(back.wires[0].coefficients, SomeMap().wires[0].coefficients);
    EXPECT_EQ(back.towers[2], SomeMap().towers[2]);
    const std::string good = Get(P("map/map.yaml"));
    auto error = [&](const std::string& from, const std::string& to) {
        std::string y = good;
        y.replace(y.find(from), from.size(), to);
        Put("map/map.yaml", y);
        return MapErrorOf(P("map"));
    };
    const std::string file = P("map/map.yaml");
    EXPECT_NE(error("degree: 2", "degree: 3").find(file + ":"), std::string::npos);
    EXPECT_NE(error("degree: 2", "degree: 3").find("wires[0].degree"), std::string::npos);
    EXPECT_NE(error("tower_points: 3", "tower_points: 4").find("tower_points"), std::string::npos);
    EXPECT_NE(error("schema: spanbench.map/2", "schema: x").find("schema"), std::string::npos);
    EXPECT_NE(error("towers: towers.pcd", "towers: ../map/towers.pcd").find("a file name"),
              std::string::npos);
    EXPECT_NE(error("voxel_m: 0.5", "voxel_m: .nan").find("not a finite number"),
              std::string::npos);
    EXPECT_NE(error("voxel_m: 0.5", "voxel_m: -1").find(file + ":4: voxel_m: out of range"),
              std::string::npos);
    Put("map/map.yaml", good);
    const std::string pcd = Get(P("map/towers.pcd"));
    Put("map/towers.pcd", pcd.substr(0, pcd.size() - 3));
    const std::string truncated = MapErrorOf(P("map"));
    EXPECT_NE(truncated.find("towers"), std::string::npos) << truncated;
    EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
}

TEST_F(DataReaders, WorldYamlAndPlyMustMatchTheRecipe) {
    config::Reader r = config::Reader::FromString(
        "name: tiny\ntowers: 3\nspan_m: 150\nspan_variation_m: 0\n"
        "terrain: {cell_m: 8, margin_m: 40}\ntrees: {count: 0}\n");
    const worlds::World w = worlds::GenerateWorld(worlds::LoadWorldRecipe(r));
    worlds::SaveWorld(w, P("world"));
    EXPECT_EQ(worlds::LoadWorld(P("world")).mesh.vertices, w.mesh.vertices);
    const std::string ply = Get(P("world/world.ply")), yaml = Get(P("world/world.yaml"));
    Put("world/world.ply", ply.substr(0, ply.size() - 100));
    EXPECT_NE(DataErrorOf([&] { worlds::LoadWorld(P("world")); }).find("truncated"),
              std::string::npos);
    Put("world/world.ply", "hello\n");
    EXPECT_NE(DataErrorOf([&] { worlds::LoadWorld(P("world")); }).find("not a PLY file"),
              std::string::npos);
    Put("world/world.ply", ply);
    Put("world/world.yaml", yaml + "recipe: {}\n");
    try {
        worlds::LoadWorld(P("world"));
        FAIL() << "duplicate recipe accepted";
    } catch (const config::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace spanbench
