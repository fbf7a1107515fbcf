// Corrupt data files under every consumer (localize, score, render, plot, map, bound): exit 2
// with one line naming the file (and line or key) — never a signal, a hang or an internal error.
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <utility>

#include "cli.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::bad_input {
namespace {

class DataCases : public Corpus {
  protected:
    static std::string MakeMap() {
        localizer::PriorMap map;
        for (int i = 0; i < 50; ++i) map.towers.emplace_back(i, 0.5f * i, 10.0f);
        localizer::SaveMap(map, Path("map"));
        return Path("map");
    }
    // Every consumer of a flight, each refusing `flight` with a line that holds `needle`.
    static void ExpectEveryConsumerRefuses(const std::string& flight, const std::string& needle) {
        const std::string gt = Path("flight") + "/groundtruth.tum";
        const std::string map = MakeMap();
        ExpectRefused(Cli("localize --map " + map + " --flight " + flight + " --method csm --out " +
                          Path("est_" + needle.substr(0, 3))),
                      {needle});
        ExpectRefused(
            Cli("score --world " + Path("world") + " --flight " + flight + " --estimate " + gt),
            {needle});
        ExpectRefused(Cli("render --world " + Path("world") + " --flight " + flight + " --out " +
                          Path("r.png")),
                      {needle});
        ExpectRefused(
            Cli("plot --flight " + flight + " --estimate " + gt + " --out " + Path("p.png")),
            {needle});
        ExpectRefused(Cli("map --flight " + flight + " --out " + Path("map_from")), {needle});
        EXPECT_FALSE(fs::exists(dir_ / "r.png"));
        EXPECT_FALSE(fs::exists(dir_ / "p.png"));
        ExpectNothingLeft(dir_ / "map_from");
    }
};

TEST_F(DataCases, MetaYamlMustSayComplete) {
    const std::string f = CopyFlight("incomplete");
    std::string meta = Read(f + "/meta.yaml");
    meta.replace(meta.find("complete: true"), 14, "complete: false");
    Write(f + "/meta.yaml", meta);
    ExpectEveryConsumerRefuses(f, f + "/meta.yaml");
    fs::remove(f + "/meta.yaml");
    ExpectRefused(Cli("score --world " + Path("world") + " --flight " + f + " --estimate " + f +
                      "/groundtruth.tum"),
                  {"no meta.yaml"});
}

TEST_F(DataCases, MetaYamlWithoutAMountTransformIsRefused) {
    // Read as an identity mount before: a lidar mounted anywhere became one at the body origin.
    for (const auto& [section, key] :
         {std::pair{"sensor", "T_body_lidar"}, {"imu", "T_body_imu"}}) {
        const std::string f = CopyFlight(std::string("no_") + key);
        YAML::Node meta = YAML::LoadFile(f + "/meta.yaml");
        ASSERT_TRUE(meta[section][key]) << "the recorder writes " << section << "." << key;
        meta[section].remove(key);
        YAML::Emitter text;
        text << meta;
        Write(f + "/meta.yaml", std::string(text.c_str()) + "\n");
        const std::string needle = std::string(section) + "." + key + ": missing required value";
        ExpectEveryConsumerRefuses(f, needle);
        ExpectRefused(Cli("bound --world " + Path("world") + " --flight " + f),
                      {f + "/meta.yaml", needle});
        // The whole section gone (bound's "internal error" before).
        meta.remove(section);
        YAML::Emitter none;
        none << meta;
        Write(f + "/meta.yaml", std::string(none.c_str()) + "\n");
        ExpectRefused(Cli("bound --world " + Path("world") + " --flight " + f),
                      {f + "/meta.yaml:1: " + section + ": missing required value"});
    }
}

TEST_F(DataCases, AWorldOtherThanTheFlightsIsRefused) {
    // Another world (same layout, another name): bound, score, render and plot gave its figures
    // for the flight and exited 0.
    Write(dir_ / "other.yaml", Read(dir_ / "tiny.yaml").replace(0, 10, "name: other"));
    const CliRun w = Cli("world --config " + Path("other.yaml") + " --out " + Path("other"));
    ASSERT_EQ(w.code, 0) << w.output;
    const std::string flight = " --flight " + Path("flight"), gt = Path("flight/groundtruth.tum");
    const std::string other = " --world " + Path("other");
    for (const std::string& args :
         {"bound" + other + flight, "score" + other + flight + " --estimate " + gt,
          "render" + other + flight + " --out " + Path("o.png"),
          "plot" + other + flight + " --estimate " + gt + " --out " + Path("o.png")}) {
        ExpectRefused(Cli(args), {"--world " + Path("other") + ": world 'other' (seed 1), but " +
                                  Path("flight") + "/meta.yaml was recorded over 'tiny' (seed 1)"});
    }
    EXPECT_FALSE(fs::exists(dir_ / "o.png"));
    const CliRun same =
        Cli("score --world " + Path("world") + flight + " --estimate " + gt);  // its own world
    EXPECT_EQ(same.code, 0) << same.output;
}

TEST_F(DataCases, ScansEmptyTextLyingTruncatedOrADirectory) {
    const std::string map = MakeMap();
    auto localize = [&](const std::string& f) {
        return Cli("localize --map " + map + " --flight " + f + " --method csm --out " +
                   Path("est_scan"));
    };
    const std::string f = CopyFlight("scans");
    const std::string scan = f + "/scans/000001.pcd", good = Read(scan);
    Write(scan, "");
    ExpectRefused(localize(f), {scan, "no DATA line"});
    Write(scan, "just some text\n");
    ExpectRefused(localize(f), {scan, "not a PCD header line"});
    std::string lying = good;
    const std::size_t w = lying.find("WIDTH "), p = lying.find("POINTS ");
    lying.replace(p, lying.find('\n', p) - p, "POINTS 999999999");
    lying.replace(w, lying.find('\n', w) - w, "WIDTH 999999999");
    Write(scan, lying);
    ExpectRefused(localize(f), {scan, "truncated"});
    Write(scan, good.substr(0, good.size() - 7));
    ExpectRefused(localize(f), {scan, "truncated"});
    fs::remove(scan);
    fs::create_directories(scan);
    ExpectRefused(localize(f), {scan, "missing (or not a file)"});
    ExpectRefused(
        Cli("render --world " + Path("world") + " --flight " + f + " --out " + Path("r.png")),
        {scan});
    ExpectNothingLeft(dir_ / "est_scan");
}

TEST_F(DataCases, TumAndImuFiles) {
    const std::string f = CopyFlight("tum");
    const std::string gt = f + "/groundtruth.tum", good = Read(gt);
    Write(gt, good + "0.9 1 2 3 0 0 0 1 7 8 9\n");
    ExpectRefused(Cli("score --world " + Path("world") + " --flight " + f + " --estimate " +
                      Path("flight") + "/groundtruth.tum"),
                  {gt + ":4: 11 columns"});
    Write(gt, good.substr(good.find('\n') + 1) + good.substr(0, good.find('\n') + 1));
    ExpectRefused(Cli("score --world " + Path("world") + " --flight " + f + " --estimate " +
                      Path("flight") + "/groundtruth.tum"),
                  {gt + ":3: time stamp"});
    Write(gt, good);
    const std::string est = Path("zero_q.tum");
    Write(est, "0.1 0 0 0 0 0 0 0\n");
    ExpectRefused(Cli("score --world " + Path("world") + " --flight " + f + " --estimate " + est),
                  {est + ":1: quaternion norm"});
    Write(est, "");
    ExpectRefused(Cli("score --world " + Path("world") + " --flight " + f + " --estimate " + est),
                  {est, "no poses"});
    const std::string imu = f + "/imu.csv", imu_good = Read(imu);
    const std::size_t l2 = imu_good.find('\n') + 1, l3 = imu_good.find('\n', l2) + 1;
    const std::size_t l4 = imu_good.find('\n', l3) + 1;
    Write(imu, imu_good.substr(0, l2) + imu_good.substr(l3, l4 - l3) +
                   imu_good.substr(l2, l3 - l2) + imu_good.substr(l4));
    const std::string map = MakeMap();
    auto localize = [&] {
        return Cli("localize --map " + map + " --flight " + f + " --method csm --out " +
                   Path("est_imu"));
    };
    ExpectRefused(localize(), {imu + ":3: t "});
    Write(imu, "t,gx,gy,gz,ax,ay,az\n");
    ExpectRefused(localize(), {imu + ": no IMU samples"});
    ExpectNothingLeft(dir_ / "est_imu");
}

TEST_F(DataCases, MapAndWorldFiles) {
    const std::string map = MakeMap();
    const std::string towers = map + "/towers.pcd", good = Read(towers);
    auto localize = [&] {
        return Cli("localize --map " + map + " --flight " + Path("flight") +
                   " --method csm --out " + Path("est_map"));
    };
    Write(towers, good.substr(0, good.size() - 3));
    ExpectRefused(localize(), {map + "/map.yaml", "towers", towers, "truncated"});
    Write(towers, good);
    std::string yaml = Read(map + "/map.yaml");
    Write(map + "/map.yaml", yaml + "voxel_m: 0.7\n");
    ExpectRefused(localize(), {map + "/map.yaml", "voxel_m", "duplicate"});
    std::string negative = yaml;
    const std::size_t v = negative.find("voxel_m: ");
    negative.replace(v, negative.find('\n', v) - v, "voxel_m: -1");
    Write(map + "/map.yaml", negative);
    ExpectRefused(localize(), {map + "/map.yaml:4: voxel_m", "out of range: must be >= 0"});
    Write(map + "/map.yaml", yaml);
    ExpectNothingLeft(dir_ / "est_map");
    // world.yaml and world.ply under a consumer of the world.
    fs::copy(shared_ / "world", dir_ / "world2", fs::copy_options::recursive);
    const std::string ply = Path("world2") + "/world.ply", ply_good = Read(ply);
    auto score = [&] {
        return Cli("score --world " + Path("world2") + " --flight " + Path("flight") +
                   " --estimate " + Path("flight") + "/groundtruth.tum");
    };
    Write(ply, ply_good.substr(0, ply_good.size() - 100));
    ExpectRefused(score(), {ply, "truncated"});
    Write(ply, ply_good);
    const std::string wy = Path("world2") + "/world.yaml", wy_good = Read(wy);
    Write(wy, wy_good + "recipe: {}\n");
    ExpectRefused(score(), {wy, "recipe", "duplicate"});
    fs::remove(wy);
    fs::create_directories(wy);
    ExpectRefused(score(), {wy, "is a directory"});
}

}  // namespace
}  // namespace spanbench::bad_input
