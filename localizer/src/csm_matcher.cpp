// Exhaustive and branch-and-bound correlative search over (x, y, z, yaw), Olson 2009 and
// Cartographer's fast correlative matcher: both return the same optimum, ties broken towards
// the smallest candidate index, because candidates are compared by one packed key.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "likelihood_grid.hpp"
#include "spanbench/localizer/csm.hpp"

namespace spanbench::localizer {
namespace {

constexpr int kIndexBits = 40;
constexpr std::uint64_t kIndexMask = (std::uint64_t(1) << kIndexBits) - 1;

// Larger key = better: higher score, then smaller candidate index.
std::uint64_t Key(std::int64_t score, std::int64_t index) {
    return (std::uint64_t(score) << kIndexBits) | (kIndexMask - std::uint64_t(index));
}

void AtomicMax(std::atomic<std::uint64_t>& a, std::uint64_t v) {
    std::uint64_t cur = a.load();
    while (cur < v && !a.compare_exchange_weak(cur, v)) {
    }
}

struct Lattice {
    int n_yaw = 0, wx = 0, wz = 0;  // half-widths in steps
    double yaw_step = 0.0;
    int nx() const { return 2 * wx + 1; }
    int nz() const { return 2 * wz + 1; }
    std::int64_t Index(int j, int dx, int dy, int dz) const {
        return ((std::int64_t(j + n_yaw) * nx() + (dx + wx)) * nx() + (dy + wx)) * nz() + (dz + wz);
    }
};

// Scan cells for one yaw: the scan rotated by Rz(yaw) R_guess, shifted by t_guess.
std::vector<Eigen::Vector3i> CellsAtYaw(const LikelihoodGrid& g,
                                        const std::vector<Eigen::Vector3f>& scan,
                                        const Eigen::Isometry3d& T_guess, double yaw) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * T_guess.linear();
    std::vector<Eigen::Vector3i> cells;
    cells.reserve(scan.size());
    for (const auto& p : scan)
        cells.push_back(g.CellOf(R * p.cast<double>() + T_guess.translation()));
    return cells;
}

std::int64_t Score(const LikelihoodGrid& g, const std::vector<Eigen::Vector3i>& cells, int level,
                   int dx, int dy, int dz) {
    std::int64_t s = 0;
    for (const auto& c : cells) s += g.At(level, c.x() + dx, c.y() + dy, c.z() + dz);
    return s;
}

struct Node {
    int dx, dy, dz;
    std::int64_t bound;
};

// Depth-first branch-and-bound below one node of one yaw (Cartographer's DFS, children sorted
// by bound). A node is pruned when even its bound with its smallest index cannot beat `best`.
void Branch(const LikelihoodGrid& g, const std::vector<Eigen::Vector3i>& cells, const Lattice& L,
            int j, const Node& node, int depth, std::atomic<std::uint64_t>& best,
            std::int64_t& nodes) {
    if (Key(node.bound, L.Index(j, node.dx, node.dy, node.dz)) <= best.load()) return;
    if (depth == 0) {
        AtomicMax(best, Key(node.bound, L.Index(j, node.dx, node.dy, node.dz)));
        return;
    }
    const int h = 1 << (depth - 1);
    Node children[8];
    int n = 0;
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c) {
                const int x = node.dx + a * h, y = node.dy + b * h, z = node.dz + c * h;
                if (x > L.wx || y > L.wx || z > L.wz) continue;
                children[n++] = {x, y, z, Score(g, cells, depth - 1, x, y, z)};
                ++nodes;
            }
        }
    }
    for (int i = 1; i < n; ++i) {  // insertion sort, best bound first
        for (int k = i; k > 0 && children[k].bound > children[k - 1].bound; --k) {
            std::swap(children[k], children[k - 1]);
        }
    }
    for (int i = 0; i < n; ++i) Branch(g, cells, L, j, children[i], depth - 1, best, nodes);
}

// Parabola vertex through (-1, a), (0, b), (1, c), clamped to half a step.
double Vertex(double a, double b, double c) {
    const double den = a - 2.0 * b + c;
    if (den >= 0.0) return 0.0;
    return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

}  // namespace

CsmConfig LoadCsmConfig(config::Reader& r) {
    CsmConfig c;
    r.Optional("resolution_m", &c.resolution_m);
    r.Check(c.resolution_m >= 0.02 && c.resolution_m <= 5.0, "resolution_m", "in [0.02, 5]");
    r.Optional("blur_sigma_m", &c.blur_sigma_m);
    r.Check(c.blur_sigma_m > 0.0 && c.blur_sigma_m <= 5.0, "blur_sigma_m", "in (0, 5]");
    r.Optional("window_xy_m", &c.window_xy_m);
    r.Check(c.window_xy_m >= 0.0 && c.window_xy_m <= 50.0, "window_xy_m", "in [0, 50]");
    r.Optional("window_z_m", &c.window_z_m);
    r.Check(c.window_z_m >= 0.0 && c.window_z_m <= 50.0, "window_z_m", "in [0, 50]");
    r.Optional("window_yaw_deg", &c.window_yaw_deg);
    r.Check(c.window_yaw_deg >= 0.0 && c.window_yaw_deg <= 180.0, "window_yaw_deg", "in [0, 180]");
    r.Optional("yaw_step_deg", &c.yaw_step_deg);
    r.Check(c.yaw_step_deg >= 0.0 && c.yaw_step_deg <= 10.0, "yaw_step_deg", "in [0, 10]");
    r.Optional("branch_depth", &c.branch_depth);
    r.Check(c.branch_depth >= 0 && c.branch_depth <= 6, "branch_depth", "in [0, 6]");
    r.Optional("branch_and_bound", &c.branch_and_bound);
    r.Optional("refine", &c.refine);
    r.Finish();
    return c;
}

CorrelativeMatcher::CorrelativeMatcher(const CsmConfig& config) : config_(config) {}
CorrelativeMatcher::~CorrelativeMatcher() = default;
CorrelativeMatcher::CorrelativeMatcher(CorrelativeMatcher&&) noexcept = default;
CorrelativeMatcher& CorrelativeMatcher::operator=(CorrelativeMatcher&&) noexcept = default;

void CorrelativeMatcher::SetReference(const std::vector<Eigen::Vector3f>& points_map) {
    grid_ = std::make_unique<LikelihoodGrid>(points_map, config_.resolution_m, config_.blur_sigma_m,
                                             config_.branch_depth);
    if (grid_->empty()) grid_.reset();
}

CsmMatch CorrelativeMatcher::Match(const std::vector<Eigen::Vector3f>& scan,
                                   const Eigen::Isometry3d& T_guess, bool branch_and_bound) const {
    CsmMatch out;
    out.T_map_scan = T_guess;
    if (!grid_ || scan.empty()) return out;
    const LikelihoodGrid& g = *grid_;
    const double res = g.resolution();
    Lattice L;
    L.wx = static_cast<int>(std::ceil(config_.window_xy_m / res - 1e-9));
    L.wz = static_cast<int>(std::ceil(config_.window_z_m / res - 1e-9));
    double r_max = 1.0;
    for (const auto& p : scan) r_max = std::max(r_max, static_cast<double>(p.head<2>().norm()));
    L.yaw_step = config_.yaw_step_deg > 0.0
                     ? config_.yaw_step_deg * M_PI / 180.0
                     : std::acos(std::max(-1.0, 1.0 - res * res / (2.0 * r_max * r_max)));
    const double yaw_window = config_.window_yaw_deg * M_PI / 180.0;
    L.n_yaw = static_cast<int>(std::ceil(yaw_window / L.yaw_step - 1e-9));
    const int depth = g.depth();
    const int step = 1 << depth;
    std::atomic<std::uint64_t> best{0};
    std::atomic<std::int64_t> nodes{0};
    // One task per yaw: the scan is rotated once, translations are integer cell shifts.
    tbb::parallel_for(tbb::blocked_range<int>(-L.n_yaw, L.n_yaw + 1), [&](const auto& range) {
        std::int64_t local_nodes = 0;
        for (int j = range.begin(); j != range.end(); ++j) {
            const auto cells = CellsAtYaw(g, scan, T_guess, j * L.yaw_step);
            if (!branch_and_bound) {
                std::uint64_t local = 0;
                for (int dx = -L.wx; dx <= L.wx; ++dx)
                    for (int dy = -L.wx; dy <= L.wx; ++dy)
                        for (int dz = -L.wz; dz <= L.wz; ++dz) {
                            local = std::max(
                                local, Key(Score(g, cells, 0, dx, dy, dz), L.Index(j, dx, dy, dz)));
                            ++local_nodes;
                        }
                AtomicMax(best, local);
                continue;
            }
            std::vector<Node> roots;
            for (int dx = -L.wx; dx <= L.wx; dx += step)
                for (int dy = -L.wx; dy <= L.wx; dy += step)
                    for (int dz = -L.wz; dz <= L.wz; dz += step) {
                        roots.push_back({dx, dy, dz, Score(g, cells, depth, dx, dy, dz)});
                        ++local_nodes;
                    }
            std::sort(roots.begin(), roots.end(),
                      [](const Node& p, const Node& q) { return p.bound > q.bound; });
            for (const Node& n : roots) Branch(g, cells, L, j, n, depth, best, local_nodes);
        }
        nodes += local_nodes;
    });
    const std::uint64_t key = best.load();
    std::int64_t index = std::int64_t(kIndexMask - (key & kIndexMask));
    out.found = true;
    out.score = std::int64_t(key >> kIndexBits);
    out.candidate = index;
    out.nodes = nodes.load();
    out.normalized_score = double(out.score) / (255.0 * scan.size());
    const int dz = int(index % L.nz()) - L.wz;
    index /= L.nz();
    const int dy = int(index % L.nx()) - L.wx;
    index /= L.nx();
    const int dx = int(index % L.nx()) - L.wx;
    const int j = int(index / L.nx()) - L.n_yaw;
    Eigen::Vector4d off(dx, dy, dz, j);
    if (config_.refine) {
        const auto cells = CellsAtYaw(g, scan, T_guess, j * L.yaw_step);
        const auto s = [&](int x, int y, int z) { return double(Score(g, cells, 0, x, y, z)); };
        const double s0 = double(out.score);
        off.x() += Vertex(s(dx - 1, dy, dz), s0, s(dx + 1, dy, dz));
        off.y() += Vertex(s(dx, dy - 1, dz), s0, s(dx, dy + 1, dz));
        off.z() += Vertex(s(dx, dy, dz - 1), s0, s(dx, dy, dz + 1));
        const auto at_yaw = [&](int jj) {
            return double(Score(g, CellsAtYaw(g, scan, T_guess, jj * L.yaw_step), 0, dx, dy, dz));
        };
        off.w() += Vertex(at_yaw(j - 1), s0, at_yaw(j + 1));
    }
    out.T_map_scan.linear() =
        Eigen::AngleAxisd(off.w() * L.yaw_step, Eigen::Vector3d::UnitZ()) * T_guess.linear();
    out.T_map_scan.translation() = T_guess.translation() + res * off.head<3>();
    return out;
}

}  // namespace spanbench::localizer
