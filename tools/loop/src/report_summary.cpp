// The summary over seeds: runs grouped by their grid values but the seed, every number's mean
// and Student-t 95 % half-width.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "spanbench/loop/report.hpp"

namespace spanbench::loop {

double StudentT975(int dof) {
    // t(0.975, n) for n = 1..30 (any statistics table); beyond, the Cornish–Fisher expansion
    // around the normal quantile (error < 1e-5 from n = 30 on).
    static const double kTable[30] = {
        12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851,
        2.364624252,  2.306004135, 2.262157163, 2.228138852, 2.200985160, 2.178812830,
        2.160368656,  2.144786688, 2.131449546, 2.119905299, 2.109815578, 2.100922040,
        2.093024054,  2.085963447, 2.079613845, 2.073873068, 2.068657610, 2.063898562,
        2.059538553,  2.055529439, 2.051830516, 2.048407142, 2.045229642, 2.042272456};
    if (dof < 1) return std::nan("");
    if (dof <= 30) return kTable[dof - 1];
    const double z = 1.959963984540054, n = dof;
    const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

std::pair<double, double> MeanCi95(const std::vector<double>& values) {
    const double n = static_cast<double>(values.size());
    if (values.empty()) return {std::nan(""), std::nan("")};
    double sum = 0.0;
    for (const double x : values) sum += x;
    const double mean = sum / n;
    if (values.size() < 2) return {mean, std::nan("")};
    double ss = 0.0;
    for (const double x : values) ss += (x - mean) * (x - mean);
    const double s = std::sqrt(ss / (n - 1));
    return {mean, StudentT975(static_cast<int>(values.size()) - 1) * s / std::sqrt(n)};
}

namespace {

YAML::Node Scalar(double x) {
    if (!std::isfinite(x)) return YAML::Node(YAML::NodeType::Null);
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.17g", x);
    return YAML::Node(std::string(buf));
}

bool Number(const YAML::Node& n, double* x) {
    if (!n.IsScalar() || n.Tag() == "!") return false;  // "!": a quoted string
    char* end = nullptr;
    *x = std::strtod(n.Scalar().c_str(), &end);
    return end && *end == '\0' && end != n.Scalar().c_str();
}

// Mean and ci95 trees of the same node of every run: objects key by key (keys every run has;
// timings left out), numbers aggregated, null if any run has null, strings left out. Returns
// false when there is nothing to aggregate.
bool Aggregate(const std::vector<YAML::Node>& nodes, YAML::Node* mean, YAML::Node* ci95) {
    const YAML::Node& first = nodes.front();
    if (first.IsMap()) {
        *mean = YAML::Node(YAML::NodeType::Map);
        *ci95 = YAML::Node(YAML::NodeType::Map);
        for (const auto& kv : first) {
            const std::string key = kv.first.Scalar();
            if (key == "frame_ms") continue;
            std::vector<YAML::Node> children;
            for (const YAML::Node& n : nodes) {
                const YAML::Node& c = n;
                if (!c.IsMap() || !c[key]) break;
                children.push_back(c[key]);
            }
            YAML::Node m, c;
            if (children.size() == nodes.size() && Aggregate(children, &m, &c)) {
                (*mean)[key] = m;
                (*ci95)[key] = c;
            }
        }
        return true;
    }
    std::vector<double> values;
    bool null = false;
    for (const YAML::Node& n : nodes) {
        double x;
        if (n.IsNull()) {
            null = true;
        } else if (Number(n, &x)) {
            values.push_back(x);
        } else {
            return false;
        }
    }
    const auto [m, c] = MeanCi95(values);
    *mean = null ? YAML::Node(YAML::NodeType::Null) : Scalar(m);
    *ci95 = null ? YAML::Node(YAML::NodeType::Null) : Scalar(c);
    return true;
}

std::vector<GridValue> GridOf(const YAML::Node& run, std::string* seed) {
    std::vector<GridValue> out;
    for (const auto& kv : run["grid"]) {
        const std::string key = kv.first.Scalar();
        if (key == "seed") {
            *seed = kv.second.Scalar();
        } else {
            out.push_back({key, kv.second.Scalar(), kv.second.Tag() != "!"});
        }
    }
    return out;
}

bool SameGrid(const std::vector<GridValue>& a, const std::vector<GridValue>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].key != b[i].key || a[i].text != b[i].text) return false;
    }
    return true;
}

}  // namespace

std::vector<SummaryPoint> Summarize(const std::vector<ReportRun>& runs) {
    std::set<std::string> seeds;
    std::vector<SummaryPoint> points;
    std::vector<std::vector<const ReportRun*>> members;
    for (const ReportRun& r : runs) {
        std::string seed;
        const std::vector<GridValue> grid = GridOf(r.parsed, &seed);
        if (!seed.empty()) seeds.insert(seed);
        std::size_t g = 0;
        while (g < points.size() && !SameGrid(points[g].grid, grid)) ++g;
        if (g == points.size()) {
            points.push_back({PointName(grid), grid, {}, {}, {}, {}, {}});
            members.emplace_back();
        }
        points[g].seeds.push_back(seed.empty() ? "null" : seed);
        points[g].runs.push_back(r.name);
        members[g].push_back(&r);
    }
    if (seeds.size() < 2) return {};
    for (std::size_t g = 0; g < points.size(); ++g) {
        SummaryPoint& p = points[g];
        p.mean = YAML::Node(YAML::NodeType::Map);
        p.ci95 = YAML::Node(YAML::NodeType::Map);
        for (const char* key : {"speed_kmh", "missing_fraction", "bound", "methods"}) {
            std::vector<YAML::Node> nodes;
            for (const ReportRun* r : members[g]) {
                const YAML::Node& run = r->parsed;
                if (run[key]) nodes.push_back(run[key]);
            }
            YAML::Node m, c;
            if (nodes.size() == members[g].size() && Aggregate(nodes, &m, &c)) {
                p.mean[key] = m;
                p.ci95[key] = c;
            }
        }
        // Consistency over the seeds where every run has a position NEES.
        for (const auto& kv : members[g].front()->parsed["methods"]) {
            const std::string method = kv.first.Scalar();
            std::vector<double> nees;
            for (const ReportRun* r : members[g]) {
                double x;
                const YAML::Node& n = r->parsed["methods"][method]["nees"];
                if (n && Number(n, &x)) nees.push_back(x);
            }
            if (nees.size() == members[g].size()) p.anees.emplace_back(method, TestAnees(nees, 3));
        }
    }
    return points;
}

}  // namespace spanbench::loop
