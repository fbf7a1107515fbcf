// libFuzzer target: what `spanbench merge` reads from a shard before it copies anything: its
// report.json and a run folder's run.json (loop/shard_inputs.hpp), and the check that the
// run's world_dir and map_dir stay inside the shard (a fixed scratch shard with a world and a
// map folder and a symbolic link out of it). The input is report.json's text, then, after a
// line "--- run.json", the run entry's.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_check.hpp"
#include "fuzz_scratch.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/loop/shard_inputs.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const fs::path shard = spanbench::fuzz::ScratchDir() / "shard";
    fs::create_directories(shard / "world");
    fs::create_directories(shard / "map_seed-1");
    std::error_code ec;
    fs::create_directory_symlink("/", shard / "escape", ec);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::string separator = "\n--- run.json\n";
    const std::size_t cut = input.find(separator);
    const std::string report = input.substr(0, cut);
    const std::string run =
        cut == std::string::npos ? std::string() : input.substr(cut + separator.size());
    const fs::path shard = spanbench::fuzz::ScratchDir() / "shard";
    spanbench::fuzz::ExpectCleanRead("shard", [&] {
        try {
            const spanbench::loop::ShardReport r =
                spanbench::loop::ReadShardReport(report, (shard / "report.json").string());
            if (r.names.size() != static_cast<std::size_t>(r.points)) {
                spanbench::fuzz::Finding("names and points disagree");
            }
            for (const auto& in_report : r.runs) {
                if (in_report.point < 1 || in_report.point > r.points) {
                    spanbench::fuzz::Finding("a run's point outside the grid");
                }
            }
            if (cut == std::string::npos) return;
            const fs::path file = shard / "a" / "run.json";
            const spanbench::loop::RunEntry e = spanbench::loop::ReadRunEntry(run, file.string());
            for (const std::string& dir : {e.world_dir, e.map_dir}) {
                const std::string inside = spanbench::loop::InsideShard(shard, dir, file, "dir");
                const fs::path real = fs::weakly_canonical(shard / inside);
                const fs::path base = fs::weakly_canonical(shard);
                if (real.string().rfind(base.string() + "/", 0) != 0) {
                    spanbench::fuzz::Finding("a folder outside the shard accepted: " + dir);
                }
            }
        } catch (const spanbench::loop::InputError& e) {  // exit 2: one line
            if (std::string(e.what()).find('\n') != std::string::npos) {
                spanbench::fuzz::Finding(std::string("message: ") + e.what());
            }
        }
    });
    return 0;
}
