// Experiment files that would run something else than they say: a snapshot frame beyond the
// run (drawn at the last frame before). A ConfigError naming file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/loop/experiment.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

fs::path TempFile() {
    return fs::temp_directory_path() /
           ("spanbench_exp_cfg_" + std::to_string(::getpid()) + ".yaml");
}

// The ConfigError of loading `text` as an experiment file: {key, line}; {"(no error)", 0}.
std::pair<std::string, int> Error(const std::string& text, std::string* what = nullptr) {
    const fs::path file = TempFile();
    std::ofstream(file, std::ios::binary) << text;
    struct Remove {
        fs::path p;
        ~Remove() { fs::remove(p); }
    } remove{file};
    try {
        LoadExperimentConfigFile(file.string());
    } catch (const config::ConfigError& e) {
        EXPECT_EQ(e.file(), file.string());
        if (what) *what = e.what();
        return {e.key(), e.line()};
    }
    return {"(no error)", 0};
}

const std::string kBasics = "name: s\nsensor: configs/sensors/vlp16_single.yaml\n";

TEST(ExperimentConfig, SnapshotFrameBeyondTheRunIsRefused) {
    const std::string runs = "runs:\n  - {name: a}\n";
    // Below -1, and at or beyond the written frames: refused at the key's line.
    EXPECT_EQ(Error(kBasics + "frames: 40\nsnapshot_frame: -2\n" + runs),
              (std::pair<std::string, int>{"snapshot_frame", 4}));
    std::string what;
    EXPECT_EQ(Error(kBasics + "frames: 40\nsnapshot_frame: 40\n" + runs, &what),
              (std::pair<std::string, int>{"snapshot_frame", 4}));
    EXPECT_NE(what.find("below the 40 frames of run 'a'"), std::string::npos) << what;
    // A run's own frames, and a grid's, count.
    EXPECT_EQ(Error(kBasics + "snapshot_frame: 25\nruns:\n  - {name: a}\n  - {name: b, frames: "
                              "20}\n",
                    &what)
                  .first,
              "snapshot_frame");
    EXPECT_NE(what.find("run 'b'"), std::string::npos) << what;
    EXPECT_EQ(Error(kBasics + "snapshot_frame: 30\ngrid:\n  frames: [-1, 30]\n").first,
              "snapshot_frame");
    // Within the run, none (-1), or the whole flight (checked once its frames are known, when
    // the run starts): accepted. Not written, the default (frame 60) draws a shorter run's last.
    for (const std::string ok :
         {"frames: 40\nsnapshot_frame: 39\n", "frames: 40\nsnapshot_frame: -1\n",
          "snapshot_frame: 500\n", "frames: 20\n"}) {
        EXPECT_EQ(Error(kBasics + ok + runs).first, "(no error)") << ok;
    }
    const ExperimentConfig c = [&] {
        std::ofstream(TempFile()) << kBasics << "frames: 40\nsnapshot_frame: 39\n" << runs;
        const ExperimentConfig loaded = LoadExperimentConfigFile(TempFile().string());
        fs::remove(TempFile());
        return loaded;
    }();
    EXPECT_EQ(c.snapshot_frame, 39);
    EXPECT_EQ(c.snapshot_frame_line, 4);
}

}  // namespace
}  // namespace spanbench::loop
