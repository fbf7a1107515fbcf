// The paper's reference figures: the shipped paper experiments load with their blocks as
// transcribed, bad blocks are refused naming file, line and key, and report.md prints the paper
// beside ours (and the two-key heat-maps) on hand-made run entries.
#include "spanbench/loop/paper.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/report.hpp"

namespace spanbench::loop {
namespace {

namespace fs = std::filesystem;

const char* kBasics =
    "name: p\nsensor: configs/sensors/vlp16_single.yaml\nmethods: [csm, secant]\n"
    "grid:\n  speed_kmh: [10, 20]\n  seed: [1, 2]\n";

std::string WriteTemp(const std::string& text) {
    const fs::path file =
        fs::temp_directory_path() / ("spanbench_paper_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << text;
    return file.string();
}

// The ConfigError's key and line for `paper_block` after the basics (6 lines).
std::pair<std::string, int> Error(const std::string& paper_block) {
    const std::string file = WriteTemp(std::string(kBasics) + paper_block);
    try {
        LoadExperimentConfigFile(file);
    } catch (const config::ConfigError& e) {
        fs::remove(file);
        EXPECT_EQ(e.file(), file);
        return {e.key(), e.line()};
    }
    fs::remove(file);
    return {"(no error)", 0};
}

const PaperRow* Find(const PaperReference& p, const std::string& ref, const std::string& method,
                     const std::string& metric, const std::string& area, PaperKind kind) {
    for (const PaperRow& r : p.rows) {
        if (r.ref == ref && r.method == method && r.metric == metric && r.area == area &&
            r.kind == kind) {
            return &r;
        }
    }
    return nullptr;
}

TEST(PaperReference, ShippedExperimentsCarryTheTranscribedFigures) {
    const ExperimentConfig flight =
        LoadExperimentConfigFile("configs/experiments/paper_flight.yaml");
    // Table 3 as the paper prints it (areas A, B, C, D), the numbers' text kept as written.
    const std::vector<std::pair<std::string, std::vector<std::string>>> table3 = {
        {"csm", {"2.802", "19.588", "2.369", "11.957"}},
        {"imu_csm", {"1.755", "3.223", "1.985", "3.933"}},
        {"secant", {"1.003", "0.996", "0.335", "0.856"}}};
    for (const auto& [method, values] : table3) {
        for (int a = 0; a < 4; ++a) {
            const std::string area(1, static_cast<char>('A' + a));
            const PaperRow* r =
                Find(flight.paper, "Table 3", method, "are_deg", area, PaperKind::kValue);
            ASSERT_NE(r, nullptr) << method << " " << area;
            EXPECT_EQ(r->value, values[a]) << method << " " << area;
        }
    }
    ASSERT_EQ(flight.points.size(), 3u);
    EXPECT_EQ(flight.points[0].name, "speed_kmh-10_seed-1");
    const PaperRow* csm_max =
        Find(flight.paper, "Table 2", "csm", "ate_max_m", "", PaperKind::kRange);
    ASSERT_NE(csm_max, nullptr);
    EXPECT_EQ(csm_max->value + ".." + csm_max->hi, "40..50");

    const ExperimentConfig sub = LoadExperimentConfigFile("configs/experiments/paper_submap.yaml");
    EXPECT_EQ(sub.frames - sub.score_first_frame, 30);
    const PaperRow* ratio = Find(sub.paper, "Table 1", "secant", "ate_m", "", PaperKind::kRatio);
    ASSERT_NE(ratio, nullptr);
    EXPECT_EQ(ratio->value, "26.9");
    EXPECT_EQ(ratio->of, "csm");
    EXPECT_NE(ratio->quote.find("ATE is 26.9% of CSM method"), std::string::npos);
    const PaperRow* t = Find(sub.paper, "Table 1", "secant", "time_s", "", PaperKind::kValue);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->value, "0.032");

    const ExperimentConfig speeds =
        LoadExperimentConfigFile("configs/experiments/paper_speeds.yaml");
    ASSERT_EQ(speeds.points.size(), 45u);  // 10..50 km/h in 5 km/h steps × 5 seeds
    EXPECT_EQ(speeds.points[5].name, "speed_kmh-15_seed-1");
    EXPECT_EQ(speeds.points[44].name, "speed_kmh-50_seed-5");
    EXPECT_EQ(speeds.frames, -1);  // the same distance at every speed
    EXPECT_NE(
        Find(speeds.paper, "Fig. 15", "secant", "rot_err_deg_per_100m", "", PaperKind::kAtMost),
        nullptr);

    const ExperimentConfig obs = LoadExperimentConfigFile("configs/experiments/observability.yaml");
    ASSERT_EQ(obs.points.size(), 25u);
    EXPECT_EQ(obs.points[0].name, "height_offset_m--10_lateral_offset_m-10");
    EXPECT_TRUE(obs.paper.rows.empty());
    const ExperimentConfig miss =
        LoadExperimentConfigFile("configs/experiments/missing_wires.yaml");
    ASSERT_EQ(miss.points.size(), 16u);
    EXPECT_EQ(*miss.points[1].settings.missing_fraction, 0.3);
    EXPECT_EQ(*miss.points[1].settings.map_missing_fraction, 0.0);
}

TEST(PaperReference, BadBlocksNameTheFileLineAndKey) {
    const std::string row = "paper:\n  source: s\n  rows:\n    - ref: Table 3\n";  // lines 7-10
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are\n      value: 2.8\n"),
              (std::pair<std::string, int>{"paper.rows[0].metric", 12}));
    EXPECT_EQ(Error(row + "      method: ndt\n      metric: are_deg\n      value: 2.8\n"),
              (std::pair<std::string, int>{"paper.rows[0].method", 11}));
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are_deg\n      value: 2,8\n").first,
              "paper.rows[0].value");
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are_deg\n      valu: 2.8\n").first,
              "paper.rows[0]");  // no kind: the row itself
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are_deg\n      value: 2.8\n"
                          "      approx: 3\n")
                  .first,
              "paper.rows[0]");  // two kinds
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are_deg\n      value: 2.8\n"
                          "      valeu: 3\n"),
              (std::pair<std::string, int>{"paper.rows[0].valeu", 14}));
    EXPECT_EQ(Error(row + "      method: csm\n      metric: are_deg\n      approx: 2\n").first,
              "paper.rows[0].quote");  // words from the text are required
    EXPECT_EQ(Error(row + "      method: secant\n      metric: ate_m\n      ratio_pct: 26.9\n"
                          "      quote: q\n")
                  .first,
              "paper.rows[0].of");
    EXPECT_EQ(Error(row + "      method: csm\n      metric: ate_m\n      range: [50, 40]\n"
                          "      quote: q\n")
                  .first,
              "paper.rows[0].range");
    EXPECT_EQ(Error(row + "      method: csm\n      metric: ate_m\n      area: b\n      value: 1\n")
                  .first,
              "paper.rows[0].area");
    EXPECT_EQ(Error(row + "      method: csm\n      metric: ate_m\n      value: 1\n"
                          "      at: {speed_kmh: 30}\n"),
              (std::pair<std::string, int>{"paper.rows[0].at", 14}));
    EXPECT_EQ(Error(row + "      method: csm\n      metric: ate_m\n      value: 1\n"
                          "      at: {speeed: 10}\n")
                  .first,
              "paper.rows[0].at.speeed");
    EXPECT_EQ(Error("paper:\n  source: s\n  rows: []\n").first, "paper.rows");
    EXPECT_EQ(Error("paper:\n  rows: []\n").first, "paper.source");
    EXPECT_EQ(Error("frames: 30\nscore_first_frame: 29\n").first, "score_first_frame");
    // A good block of every kind loads; `at` matches a point written either way (10 or 10.0).
    EXPECT_EQ(Error(row + "      method: csm\n      metric: ate_m\n      value: 1\n"
                          "      at: {speed_kmh: 10.0}\n"
                          "    - {ref: T, method: secant, metric: ate_m, ratio_pct: 2, of: csm, "
                          "quote: q}\n    - {ref: T, absent: true, quote: q}\n")
                  .first,
              "(no error)");
}

// A run entry as report.json holds one (the keys the paper rows and heat-maps read).
YAML::Node Entry(const std::string& grid, double csm_ate, double secant_ate, double secant_are_a,
                 int lost) {
    char json[2048];
    std::snprintf(json, sizeof(json),
                  "{\"name\": \"x\", \"grid\": {%s}, \"methods\": {"
                  "\"csm\": {\"ate_m\": {\"all\": {\"mean\": %g, \"max\": 40}, \"span\": "
                  "{\"mean\": %g}}, \"are_deg\": {\"all\": {\"mean\": 1}}, \"areas\": {\"A\": "
                  "{\"zone\": \"T0\", \"frames\": 5, \"ate_m\": {\"mean\": 2}, \"are_deg\": "
                  "{\"mean\": 2.5}}, \"B\": {\"zone\": \"S0\", \"frames\": 5, \"ate_m\": "
                  "{\"mean\": 9}, \"are_deg\": {\"mean\": 20}}}, \"frame_ms\": {\"mean\": 4, "
                  "\"total\": 40}, \"frames\": 10, \"lost_frames\": 0},"
                  "\"secant\": {\"ate_m\": {\"all\": {\"mean\": %g}, \"span\": {\"mean\": %g}}, "
                  "\"are_deg\": {\"all\": {\"mean\": 1}}, \"areas\": {\"A\": {\"zone\": \"T0\", "
                  "\"frames\": 5, \"ate_m\": {\"mean\": 1}, \"are_deg\": {\"mean\": %g}}, "
                  "\"B\": {\"zone\": \"S0\", \"frames\": 5}}, "
                  "\"frame_ms\": {\"mean\": 3, \"total\": 30}, \"frames\": 10, \"lost_frames\": "
                  "%d}}}",
                  grid.c_str(), csm_ate, csm_ate, secant_ate, secant_ate, secant_are_a, lost);
    return YAML::Load(json);
}

PaperReference HandMadePaper() {
    PaperReference p;
    p.source = "The hand-made paper.";
    PaperRow value{"Table 3", "secant", "are_deg", "A", {}, PaperKind::kValue, "1.003"};
    PaperRow ratio{"Table 1",         "secant", "ate_m", "",    {},
                   PaperKind::kRatio, "26.9",   "",      "csm", "ATE is 26.9% of CSM"};
    PaperRow range{"Table 2", "csm", "ate_max_m", "", {}, PaperKind::kRange, "40", "50", "", "q"};
    PaperRow most{"Fig. 15",          "secant", "frame_ms", "", {{"speed_kmh", "20", true}},
                  PaperKind::kAtMost, "1",      "",         "", "within 1"};
    PaperRow absent{"Table 4", "", "", "",         {},        PaperKind::kAbsent,
                    "",        "", "", "Table 4.", "no cells"};
    PaperRow same_quote = ratio;  // one footnote for both
    same_quote.metric = "are_deg";
    p.rows = {value, ratio, same_quote, range, most, absent};
    return p;
}

TEST(PaperMarkdown, PrintsThePaperBesideOursWithTheDifference) {
    // Two speeds × two seeds: csm ATE 10 and 12, secant 2 and 3 (ratios 20 % and 25 %).
    const std::vector<YAML::Node> runs = {Entry("\"speed_kmh\": 10, \"seed\": 1", 10, 2, 1.0, 0),
                                          Entry("\"speed_kmh\": 10, \"seed\": 2", 12, 3, 1.2, 0),
                                          Entry("\"speed_kmh\": 20, \"seed\": 1", 10, 2, 0.8, 0),
                                          Entry("\"speed_kmh\": 20, \"seed\": 2", 12, 3, 1.0, 0)};
    std::ostringstream o;
    PaperMarkdown(o, HandMadePaper(), runs);
    const std::string md = o.str();
    // Table 3, area A at 10 km/h: mean 1.1, ci t(0.975,1)·s/√2 = 12.706·0.1 = 1.27; 1.1 − 1.003.
    EXPECT_NE(md.find("| Table 3 | speed_kmh-10 | secant | are_deg | A | 1.003 | 1.1 ± 1.3 | "
                      "+0.097 (×1.1) |"),
              std::string::npos)
        << md;
    // The ratio: mean of 20 % and 25 % = 22.5 %, ci 12.706·2.5 = 31.8; 22.5 − 26.9 = −4.4.
    EXPECT_NE(md.find("| Table 1 | speed_kmh-20 | secant | ate_m | all | 26.9 % of csm | "
                      "22.5 ± 32 % | -4.4 (×0.836) | [1] |"),
              std::string::npos)
        << md;
    // The range: csm's largest error 40 in every run is inside 40–50.
    EXPECT_NE(md.find("| csm | ate_max_m | all | 40 – 50 | 40 ± 0 | inside |"), std::string::npos)
        << md;
    // `at`: the bound row only at 20 km/h; secant's 3 ms frame is 2 above "within 1".
    EXPECT_NE(md.find("| Fig. 15 | speed_kmh-20 | secant | frame_ms | all | ≤ 1 | 3 ± 0 | "
                      "+2 above |"),
              std::string::npos)
        << md;
    EXPECT_EQ(md.find("| Fig. 15 | speed_kmh-10"), std::string::npos) << md;
    EXPECT_NE(md.find("| Table 4 | | | | | no number in the text |"), std::string::npos) << md;
    EXPECT_NE(md.find("[1] Table 1: “ATE is 26.9% of CSM”\n[2] Table 2: “q”\n"), std::string::npos)
        << md;
    EXPECT_NE(
        md.find("| secant | are_deg | all | 26.9 % of csm | 100 ± 0 % | +73.1 (×3.72) | [1] |"),
        std::string::npos)
        << md;
    EXPECT_NE(md.find("Table 4: “Table 4.” — no cells"), std::string::npos) << md;

    // report.json keeps the block; read back, it prints the same.
    ReportDoc doc;
    doc.name = "p";
    doc.paper = HandMadePaper();
    const YAML::Node report = YAML::Load(ReportJson(doc));
    ASSERT_TRUE(report["paper"]);
    EXPECT_EQ(report["paper"]["rows"][0]["value"].Scalar(), "1.003");
    std::ostringstream again;
    PaperMarkdown(again, PaperFromJson(report["paper"], "report.json"), runs);
    EXPECT_EQ(again.str(), md);
}

TEST(PaperMarkdown, HeatmapOfTwoGridKeysMarksFailures) {
    // height × lateral, two seeds each; secant fails (span ATE 4 m) at height 5, lateral 30.
    std::vector<YAML::Node> runs;
    for (const char* h : {"-5", "5"}) {
        for (const char* l : {"10", "30"}) {
            const bool bad = std::string(h) == "5" && std::string(l) == "30";
            for (int seed : {1, 2}) {
                const std::string grid = std::string("\"height_offset_m\": ") + h +
                                         ", \"lateral_offset_m\": " + l +
                                         ", \"seed\": " + std::to_string(seed);
                runs.push_back(Entry(grid, 10, bad ? 3.0 + seed - 1 : 0.5, 1.0, bad ? 1 : 0));
            }
        }
    }
    std::ostringstream o;
    GridHeatmaps(o, runs);
    const std::string md = o.str();
    EXPECT_NE(md.find("## height_offset_m × lateral_offset_m"), std::string::npos) << md;
    EXPECT_NE(md.find("**secant**\n\n| height_offset_m \\ lateral_offset_m | 10 | 30 |"),
              std::string::npos)
        << md;
    // Mean of 3 and 4 m = 3.5 m, one lost of 10 frames = 10 %.
    EXPECT_NE(md.find("| 5 | 0.5 · 0 % | 3.5 · 10 % ✗ |"), std::string::npos) << md;
    EXPECT_NE(md.find("| -5 | 0.5 · 0 % | 0.5 · 0 % |"), std::string::npos) << md;
    // One varying key: no heat-map.
    std::ostringstream one;
    GridHeatmaps(one,
                 {Entry("\"speed_kmh\": 10", 1, 1, 1, 0), Entry("\"speed_kmh\": 20", 1, 1, 1, 0)});
    EXPECT_EQ(one.str(), "");
    // A text key (a flight pattern) is no axis: with one numeric key left, no heat-map.
    std::ostringstream text;
    GridHeatmaps(text, {Entry("\"world_sample\": 0, \"flight_pattern\": \"beside\"", 1, 1, 1, 0),
                        Entry("\"world_sample\": 0, \"flight_pattern\": \"hover\"", 1, 1, 1, 0),
                        Entry("\"world_sample\": 1, \"flight_pattern\": \"beside\"", 1, 1, 1, 0),
                        Entry("\"world_sample\": 1, \"flight_pattern\": \"hover\"", 1, 1, 1, 0)});
    EXPECT_EQ(text.str(), "");
    EXPECT_FALSE(
        HeatmapOf({Entry("\"world_sample\": 0, \"flight_pattern\": \"beside\"", 1, 1, 1, 0),
                   Entry("\"world_sample\": 1, \"flight_pattern\": \"hover\"", 1, 1, 1, 0)}));
}

}  // namespace
}  // namespace spanbench::loop
