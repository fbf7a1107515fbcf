// report.md's paper comparison (the experiment's `paper:` rows beside our figures) and the
// heat-map tables of a two-key grid.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "report_text.hpp"
#include "spanbench/loop/grid.hpp"
#include "spanbench/loop/paper.hpp"
#include "spanbench/loop/report.hpp"

namespace spanbench::loop {
namespace {

std::string Fmt(const char* format, double a, double b = 0) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), format, a, b);
    return buf;
}

// Runs grouped by their grid values but the seed, in order of first appearance.
struct Group {
    std::vector<GridValue> grid;
    std::vector<const YAML::Node*> runs;
    std::string name() const { return PointName(grid); }
};

std::vector<Group> GroupsOf(const std::vector<YAML::Node>& runs) {
    std::vector<Group> groups;
    std::map<std::string, std::size_t> index;
    for (const YAML::Node& r : runs) {
        Group g;
        for (const auto& kv : r["grid"]) {
            if (kv.first.Scalar() == "seed") continue;
            g.grid.push_back({kv.first.Scalar(), kv.second.Scalar(), kv.first.Scalar() != "run"});
        }
        const std::string name = g.name();
        const auto [it, fresh] = index.emplace(name, groups.size());
        if (fresh) groups.push_back(std::move(g));
        groups[it->second].runs.push_back(&r);
    }
    return groups;
}

bool Applies(const PaperRow& row, const Group& g) {
    for (const GridValue& a : row.at) {
        bool found = false;
        for (const GridValue& v : g.grid) found = found || (v.key == a.key && v.text == a.text);
        if (!found) return false;
    }
    return true;
}

// Ours for one run: the metric, or the ratio in percent of the `of` method's.
double Ours(const PaperRow& row, const YAML::Node& run) {
    const double x = PaperMetricValue(run["methods"][row.method], row.metric, row.area);
    if (row.kind != PaperKind::kRatio) return x;
    return 100.0 * x / PaperMetricValue(run["methods"][row.of], row.metric, row.area);
}

std::string PaperText(const PaperRow& r) {
    switch (r.kind) {
        case PaperKind::kValue:
            return r.value;
        case PaperKind::kApprox:
            return "≈ " + r.value;
        case PaperKind::kRange:
            return r.value + " – " + r.hi;
        case PaperKind::kAtMost:
            return "≤ " + r.value;
        case PaperKind::kRatio:
            return r.value + " % of " + r.of;
        case PaperKind::kAbsent:
            break;
    }
    return "no number in the text";
}

std::string Difference(const PaperRow& r, double ours) {
    if (!std::isfinite(ours) || r.kind == PaperKind::kAbsent) return "";
    const double lo = std::strtod(r.value.c_str(), nullptr);
    const double hi = r.kind == PaperKind::kRange ? std::strtod(r.hi.c_str(), nullptr) : lo;
    if (r.kind == PaperKind::kRange || r.kind == PaperKind::kAtMost) {
        if (ours > hi) return Fmt("%+.3g above", ours - hi);
        if (r.kind == PaperKind::kRange && ours < lo) return Fmt("%+.3g below", ours - lo);
        return "inside";
    }
    return Fmt("%+.3g", ours - lo) + Fmt(" (×%.3g)", lo != 0 ? ours / lo : std::nan(""));
}

}  // namespace

void PaperMarkdown(std::ostringstream& o, const PaperReference& paper,
                   const std::vector<YAML::Node>& runs) {
    const std::vector<Group> groups = GroupsOf(runs);
    o << "## The paper beside ours\n\n" << paper.source << "\n\n";
    o << "Ours: the mean over the grid point's seeds (± the Student-t 95 % interval with two or "
         "more); a ratio row is the method's metric in percent of the other method's. The "
         "difference is ours − the paper's (× ours / the paper's); a range or bound says "
         "whether ours is inside.\n\n";
    o << "| ref | grid point | method | metric | area | paper | ours | ours − paper | source |\n";
    o << "|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> quotes;
    for (const PaperRow& row : paper.rows) {
        std::string src;
        if (!row.quote.empty() || !row.note.empty()) {  // one footnote per distinct text
            const std::string q =
                row.ref + ": " + (row.quote.empty() ? "" : "“" + row.quote + "”") +
                (row.note.empty() ? "" : (row.quote.empty() ? "" : " — ") + row.note);
            std::size_t i = 0;
            while (i < quotes.size() && quotes[i] != q) ++i;
            if (i == quotes.size()) quotes.push_back(q);
            src = "[" + std::to_string(i + 1) + "]";
        }
        if (row.method.empty()) {  // a note on a whole table or figure
            o << "| " << row.ref << " | | | | | " << PaperText(row) << " | | | " << src << " |\n";
            continue;
        }
        for (const Group& g : groups) {
            if (!Applies(row, g)) continue;
            std::vector<double> xs;
            for (const YAML::Node* r : g.runs) {
                const double x = Ours(row, *r);
                if (std::isfinite(x)) xs.push_back(x);
            }
            std::string ours = "-";
            double mean = std::nan("");
            if (!xs.empty()) {
                const auto [m, ci] = MeanCi95(xs);
                mean = m;
                ours = std::isfinite(ci) ? Fmt("%.3g ± %.2g", m, ci) : Fmt("%.3g", m);
                if (row.kind == PaperKind::kRatio) ours += " %";
            }
            o << "| " << row.ref << " | " << g.name() << " | " << row.method << " | " << row.metric
              << " | " << (row.area.empty() ? "all" : row.area) << " | " << PaperText(row) << " | "
              << ours << " | " << Difference(row, mean) << " | " << src << " |\n";
        }
    }
    o << "\n";
    for (std::size_t i = 0; i < quotes.size(); ++i) {
        o << "[" << i + 1 << "] " << quotes[i] << "\n";
    }
    if (!quotes.empty()) o << "\n";
}

namespace {

// A grid key whose values are numbers (not "run", a world, a map content, a flight pattern or
// a conditions file).
bool NumericGridKey(const std::string& key) {
    for (const auto& [k, type] : GridKeys()) {
        if (k == key) return type != GridType::kString;
    }
    return false;
}

}  // namespace

std::optional<Heatmap> HeatmapOf(const std::vector<YAML::Node>& runs) {
    if (runs.empty()) return std::nullopt;
    // The numeric grid keys (but the seed) in the order written, with their values in order.
    std::vector<std::pair<std::string, std::vector<std::string>>> keys;
    for (const YAML::Node& r : runs) {
        for (const auto& kv : r["grid"]) {
            const std::string k = kv.first.Scalar();
            if (k == "seed" || !NumericGridKey(k)) continue;  // text keys make no axis
            auto it = keys.begin();
            while (it != keys.end() && it->first != k) ++it;
            if (it == keys.end()) it = keys.insert(keys.end(), {k, {}});
            bool seen = false;
            for (const std::string& v : it->second) seen = seen || v == kv.second.Scalar();
            if (!seen) it->second.push_back(kv.second.Scalar());
        }
    }
    std::vector<std::pair<std::string, std::vector<std::string>>> varying;
    for (const auto& k : keys) {
        if (k.second.size() > 1) varying.push_back(k);
    }
    if (varying.size() != 2) return std::nullopt;
    Heatmap h;
    h.row_key = varying[0].first, h.rows = varying[0].second;
    h.col_key = varying[1].first, h.cols = varying[1].second;
    auto value_of = [](const YAML::Node& run, const std::string& key) {
        return run["grid"][key] ? run["grid"][key].Scalar() : std::string();
    };
    for (const auto& kv : runs.front()["methods"]) {
        const std::string method = kv.first.Scalar();
        h.methods.push_back(method);
        auto& cells = h.cells[method];
        for (const std::string& rv : h.rows) {
            cells.emplace_back();
            for (const std::string& cv : h.cols) {
                double ate = 0, lost = 0;
                int n = 0;
                for (const YAML::Node& run : runs) {
                    if (value_of(run, h.row_key) != rv || value_of(run, h.col_key) != cv) continue;
                    const YAML::Node& m = run["methods"][method];
                    const double frames = ReportNumber(m["frames"]);
                    int span_frames = 0;  // the span statistics are 0 without span frames
                    for (const auto& a : m["areas"]) {
                        const std::string zone = a.second["zone"].Scalar();
                        if (!zone.empty() && zone[0] == 'S') {
                            span_frames += a.second["frames"].as<int>();
                        }
                    }
                    ate +=
                        span_frames > 0 ? ReportNumber(m["ate_m"]["span"]["mean"]) : std::nan("");
                    lost += frames > 0 ? 100.0 * ReportNumber(m["lost_frames"]) / frames : 0.0;
                    ++n;
                }
                if (n == 0) ate = std::nan("");
                cells.back().push_back({ate / n, lost / n});
            }
        }
    }
    return h;
}

void GridHeatmaps(std::ostringstream& o, const std::vector<YAML::Node>& runs) {
    const std::optional<Heatmap> h = HeatmapOf(runs);
    if (!h) return;
    o << "## " << h->row_key << " × " << h->col_key << "\n\n";
    o << "Each cell: span ATE mean [m] · lost frames [% of the run's frames], the mean over the "
         "cell's seeds; ✗ marks a failure (span ATE mean above 3 m or more than 10 % of the "
         "frames lost; -: no span frames). `"
      << h->row_key << "` down, `" << h->col_key << "` across.\n\n";
    for (const std::string& method : h->methods) {
        o << "**" << method << "**\n\n| " << h->row_key << " \\ " << h->col_key << " |";
        for (const std::string& c : h->cols) o << " " << c << " |";
        o << "\n|---|";
        for (std::size_t i = 0; i < h->cols.size(); ++i) o << "---|";
        o << "\n";
        for (std::size_t r = 0; r < h->rows.size(); ++r) {
            o << "| " << h->rows[r] << " |";
            for (const Heatmap::Cell& cell : h->cells.at(method)[r]) {
                if (!std::isfinite(cell.span_ate_m)) {
                    o << " - |";
                    continue;
                }
                o << Fmt(" %.3g · %.0f %%", cell.span_ate_m, cell.lost_pct)
                  << (cell.span_ate_m > 3.0 || cell.lost_pct > 10.0 ? " ✗" : "") << " |";
            }
            o << "\n";
        }
        o << "\n";
    }
}

}  // namespace spanbench::loop
