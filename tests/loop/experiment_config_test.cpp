// Experiment files that would run something else than they say: a snapshot frame beyond the
// run (drawn at the last frame before), a file cut short (what was left ran with defaults for
// the rest), an empty value (read as the string "null"), a directory where a flight file goes.
// Each is a ConfigError naming file, line and key. And methods' variants (ablations): loaded
// with their keys set over the method's file, refused like any config.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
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

// Cuts of the shipped file `name` (its text) that must be refused: every one (`every`), or the
// middle of each line and each line break before the section that says what runs.
void ExpectCutsRefused(const std::string& name, const std::string& text, bool every) {
    const std::size_t runs = std::min(text.find("\nruns:"), text.find("\ngrid:"));
    ASSERT_NE(runs, std::string::npos) << name;
    std::vector<std::size_t> cuts;
    for (std::size_t s = 0; s < text.size();) {
        const std::size_t e = std::min(text.find('\n', s), text.size());
        if (every) {
            for (std::size_t c = std::max<std::size_t>(s, 1); c <= e && c < text.size(); ++c) {
                cuts.push_back(c);
            }
        } else {
            if (s > 0 && s <= runs + 1) cuts.push_back(s);  // after a whole line
            if (e - s >= 2) cuts.push_back(s + (e - s) / 2);
        }
        s = e + 1;
    }
    for (const std::size_t cut : cuts) {
        std::string what;
        const auto [key, line] = Error(text.substr(0, cut), &what);
        EXPECT_NE(key, "(no error)")
            << name << " cut at byte " << cut << " loads, ending '"
            << text.substr(cut > 40 ? cut - 40 : 0, cut > 40 ? 40 : cut) << "'";
        EXPECT_GT(line, 0) << name << " cut at " << cut << ": " << what;
    }
    EXPECT_GT(cuts.size(), 10u) << name;
}

TEST(ExperimentConfig, TruncatedFilesAreRefused) {
    // The demo's experiment: every cut (all but the whole file) is refused. Before, a cut after
    // any complete line ran the default experiment's settings for the rest (a cut after
    // `name: default` ran five methods over the default world), and one after `flight:
    // configs/flights/` named the folder, not the key.
    std::ostringstream demo;
    demo << std::ifstream("configs/experiments/default.yaml").rdbuf();
    ExpectCutsRefused("default.yaml", demo.str(), true);
    // Every shipped experiment: each cut mid-line and each cut before `runs:` / `grid:`.
    for (const auto& e : fs::directory_iterator("configs/experiments")) {
        std::ostringstream text;
        text << std::ifstream(e.path()).rdbuf();
        ExpectCutsRefused(e.path().filename().string(), text.str(), false);
    }
    std::string what;
    EXPECT_EQ(Error(kBasics + "frames: 40", &what), (std::pair<std::string, int>{"", 3}));
    EXPECT_NE(what.find("no line break: a file cut short?"), std::string::npos) << what;
    EXPECT_EQ(Error(kBasics + "frames: 40\n", &what), (std::pair<std::string, int>{"runs", 3}));
    EXPECT_NE(what.find("`runs:` or `grid:`"), std::string::npos) << what;
}

TEST(ExperimentConfig, AnEmptyValueOrAFolderForAFileIsRefused) {
    const std::string runs = "runs:\n  - {name: a}\n";
    // Read as the string "null" before: a method config folder "null/", a run named "null".
    EXPECT_EQ(Error(kBasics + "localizer_configs:\n" + runs),
              (std::pair<std::string, int>{"localizer_configs", 3}));
    EXPECT_EQ(Error("name:\n" + runs), (std::pair<std::string, int>{"name", 1}));
    EXPECT_EQ(Error(kBasics + "runs:\n  - {name: }\n").first, "runs[0].name");
    // A folder where a flight file goes: named by the key (before: "configs/flights/:0:").
    std::string what;
    EXPECT_EQ(Error(kBasics + "flight: configs/flights/\n" + runs, &what),
              (std::pair<std::string, int>{"flight", 3}));
    EXPECT_NE(what.find("configs/flights/ is not one"), std::string::npos) << what;
}

// A variant is its method's config file with `set:` merged over it, key by key.
TEST(ExperimentConfig, MethodVariantsSetKeysOverTheMethodsFile) {
    const ExperimentConfig c = LoadExperimentConfigFile("configs/experiments/ablations.yaml");
    ASSERT_EQ(c.methods.size(), 6u);
    EXPECT_EQ(c.methods[0], "secant_plus");
    EXPECT_EQ(c.methods[3], "secant_plus_rigid");
    ASSERT_EQ(c.variants.size(), 4u);
    const auto& rigid = std::get<localizer::SecantPlusLocalizerConfig>(c.variants[2].config);
    EXPECT_EQ(rigid.measurement.sag_temperature_sigma_k, 0.0);
    EXPECT_EQ(rigid.measurement.swing_sigma_deg, 0.0);
    // Keys the variant leaves alone keep the file's values (secant_plus.yaml: 13.8, 2000).
    EXPECT_EQ(rigid.measurement.wire_gate_chi2, 13.8);
    EXPECT_EQ(rigid.measurement.max_wire_points, 2000);
    const auto& no_wires = std::get<localizer::SecantPlusLocalizerConfig>(c.variants[0].config);
    EXPECT_EQ(no_wires.measurement.max_wire_points, 0);
    EXPECT_EQ(no_wires.measurement.sag_temperature_sigma_k, 15.0);
}

TEST(ExperimentConfig, BadMethodVariantsAreRefused) {
    const std::string runs = "runs:\n  - {name: a}\n";
    const auto variant = [&](const std::string& entry) {
        return Error(kBasics + "methods:\n  - secant_plus\n  - " + entry + "\n" + runs);
    };
    // A key the method does not have, at its own line of the experiment file.
    EXPECT_EQ(variant("{name: v, method: secant_plus, set: {measurement: {wire_gate: 1}}}"),
              (std::pair<std::string, int>{"measurement.wire_gate", 5}));
    EXPECT_EQ(variant("{name: v, method: secant_plus, set: {max_iterations: 0}}"),
              (std::pair<std::string, int>{"max_iterations", 5}));
    EXPECT_EQ(variant("{name: v, method: nope}").first, "methods[1].method");
    EXPECT_EQ(variant("{name: v, method: secant_plus, sett: {}}").first, "methods[1].sett");
    EXPECT_EQ(variant("{name: secant_plus, method: secant_plus}").first, "methods");
    EXPECT_EQ(variant("{name: ../x, method: secant_plus}").first, "methods[1].name");
    EXPECT_EQ(variant("[a, b]").first, "methods");
    EXPECT_EQ(Error(kBasics + "methods: []\n" + runs).first, "methods");
}

}  // namespace
}  // namespace spanbench::loop
