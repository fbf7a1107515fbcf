// What spanbench merge reads from a shard (loop/shard_inputs.hpp), on the inputs fuzz_merge and
// its seeds found: a run.json folder through a link to a shorter path (a crash before), a YAML
// error quoting a newline (a two-line message), a grid point whose name holds a '.' (refused as
// "not an id" before, so a grid over speed_kmh: [20.5] could not be merged).
#include "spanbench/loop/shard_inputs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "spanbench/loop/errors.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const std::string kReport =
    "{\"schema\": \"spanbench.report/1\", \"name\": \"g\",\n"
    " \"partial\": {\"shard\": \"1/2\", \"index\": 1, \"count\": 2, \"points\": 2, "
    "\"config_hash\": \"ab\", \"firings\": 10, \"raycast_s\": 0.5, \"sensor_firings_per_s\": 20, "
    "\"names\": [\"speed_kmh-20.5_seed-1\", \"speed_kmh-30_seed-1\"]},\n"
    " \"sim\": {\"frames\": 2, \"rays\": 9},\n"
    " \"maps\": [{\"dir\": \"map_seed-1\", \"wires\": 3, \"bytes_per_wire_max\": 72, "
    "\"raw_wire_cloud_bytes\": 5, \"separation_precision\": 1, \"separation_recall\": 0.5}],\n"
    " \"runs\": [{\"name\": \"speed_kmh-20.5_seed-1\", \"point\": 1}]}\n";

TEST(ShardInputs, AReportIsReadTypedAndChecked) {
    const ShardReport r = ReadShardReport(kReport, "s/report.json");
    EXPECT_EQ(r.points, 2);
    ASSERT_EQ(r.runs.size(), 1u);
    EXPECT_EQ(r.runs[0].name, "speed_kmh-20.5_seed-1");
    EXPECT_EQ(r.maps.at(0).wires, 3);
    EXPECT_TRUE(r.paper.IsNull());
    auto error = [](const std::string& from, const std::string& to) {
        std::string text = kReport;
        text.replace(text.find(from), from.size(), to);
        return ErrorOf([&] { ReadShardReport(text, "s/report.json"); });
    };
    EXPECT_NE(error("\"point\": 1}", "\"point\": 3}").find("runs[].point: 3 is not one of"),
              std::string::npos);
    EXPECT_NE(
        error("\"name\": \"speed_kmh-20.5_seed-1\", \"point\"", "\"name\": \"../x\", \"point\"")
            .find("run name '../x' is not a folder name"),
        std::string::npos);
    EXPECT_NE(error("\"rays\": 9", "\"rays\": \"many\"").find("sim.rays: not a whole number"),
              std::string::npos);
    EXPECT_NE(error(" \"sim\": {\"frames\": 2, \"rays\": 9},\n", "").find("sim: missing"),
              std::string::npos);
    // A YAML error quoting the input's newline: still one line.
    const std::string yaml =
        ErrorOf([] { ReadShardReport("{\"a\": \"\\q\n\"}", "s/report.json"); });
    EXPECT_NE(yaml.find("s/report.json: not a report"), std::string::npos) << yaml;
    EXPECT_EQ(yaml.find('\n'), std::string::npos) << yaml;
}

TEST(ShardInputs, FoldersOutsideTheShardAreRefusedNeverFollowed) {
    const fs::path shard =
        fs::temp_directory_path() / ("spanbench_shard_inputs_" + std::to_string(::getpid()));
    fs::create_directories(shard / "world");
    fs::create_directory_symlink("/", shard / "escape");
    const fs::path file = shard / "a" / "run.json";
    EXPECT_EQ(InsideShard(shard, "world", file, "world_dir"), "world");
    for (const std::string bad : {"../../x", "/x", "", ".", "escape/etc", "escape"}) {
        // "escape/etc" resolves to /etc, shorter than the shard's path: this comparison read
        // past the end of the resolved path before (a segmentation fault).
        EXPECT_NE(ErrorOf([&] {
                      InsideShard(shard, bad, file, "world_dir");
                  }).find("world_dir '" + bad + "' is not a folder inside its shard"),
                  std::string::npos)
            << bad;
    }
    fs::remove_all(shard);
}

TEST(ShardInputs, ARunEntryNamesItsMissingOrBadKeys) {
    const std::string entry =
        "{\"name\": \"a\", \"point\": 1, \"world_dir\": \"world\", \"map_dir\": \"map\", "
        "\"methods\": {\"csm\": {}, \"secant\": {}}}\n";
    const RunEntry e = ReadRunEntry(entry, "s/a/run.json");
    EXPECT_EQ(e.methods, (std::vector<std::string>{"csm", "secant"}));
    EXPECT_EQ(e.json.back(), '}');
    auto error = [&](const std::string& from, const std::string& to) {
        std::string text = entry;
        text.replace(text.find(from), from.size(), to);
        return ErrorOf([&] { ReadRunEntry(text, "s/a/run.json"); });
    };
    EXPECT_NE(error("\"map_dir\": \"map\", ", "").find("s/a/run.json: map_dir: missing"),
              std::string::npos);
    EXPECT_NE(error("\"csm\"", "\"../csm\"").find("'../csm' is not a method's id"),
              std::string::npos);
    EXPECT_NE(error("\"point\": 1", "\"point\": [1]").find("point: missing (or not a value)"),
              std::string::npos);
}

}  // namespace
}  // namespace spanbench::loop
