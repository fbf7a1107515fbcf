// The lattice search: per yaw, the scan is rotated once and translations are integer cell
// shifts; branch-and-bound descends the max grids depth first.
#include "csm_search.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

namespace spanbench::localizer {
namespace {

void AtomicMax(std::atomic<std::uint64_t>& a, std::uint64_t v) {
    std::uint64_t cur = a.load();
    while (cur < v && !a.compare_exchange_weak(cur, v)) {
    }
}

struct Node {
    int dx, dy, dz;
    std::int64_t bound;
};

// What one yaw's search reads: the grid, the lattice, the yaw and the scan's cells at it.
struct YawSearch {
    const LikelihoodGrid& g;
    const Lattice& L;
    int j;
    std::vector<Eigen::Vector3i> cells;

    // Score of the box of `size` cells at (dx, dy, dz) on `level`, plus the prior's maximum.
    std::int64_t Bound(int level, int dx, int dy, int dz, int size) const {
        return Score(g, cells, level, dx, dy, dz) + L.Prior(j, dx, dy, dz, size);
    }
};

// Every candidate of one yaw; the largest key.
std::uint64_t Exhaustive(const YawSearch& s, std::int64_t& nodes) {
    const Lattice& L = s.L;
    std::uint64_t best = 0;
    for (int dx = -L.wx; dx <= L.wx; ++dx)
        for (int dy = -L.wx; dy <= L.wx; ++dy)
            for (int dz = -L.wz; dz <= L.wz; ++dz) {
                best = std::max(best, L.key(s.Bound(0, dx, dy, dz, 1), L.Index(s.j, dx, dy, dz)));
                ++nodes;
            }
    return best;
}

// The up to 8 children of a node at `depth`, sorted best bound first (insertion sort).
int Children(const YawSearch& s, const Node& node, int depth, Node* children, std::int64_t& nodes) {
    const Lattice& L = s.L;
    const int h = 1 << (depth - 1);
    int n = 0;
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            for (int c = 0; c < 2; ++c) {
                const int x = node.dx + a * h, y = node.dy + b * h, z = node.dz + c * h;
                if (x > L.wx || y > L.wx || z > L.wz) continue;
                children[n++] = {x, y, z, s.Bound(depth - 1, x, y, z, h)};
                ++nodes;
            }
        }
    }
    for (int i = 1; i < n; ++i) {
        for (int k = i; k > 0 && children[k].bound > children[k - 1].bound; --k) {
            std::swap(children[k], children[k - 1]);
        }
    }
    return n;
}

// Depth-first branch-and-bound below one node (Cartographer's DFS). A node is pruned when even
// its bound with its smallest index cannot beat `best`.
void Branch(const YawSearch& s, const Node& node, int depth, std::atomic<std::uint64_t>& best,
            std::int64_t& nodes) {
    const std::uint64_t key = s.L.key(node.bound, s.L.Index(s.j, node.dx, node.dy, node.dz));
    if (key <= best.load()) return;
    if (depth == 0) {
        AtomicMax(best, key);
        return;
    }
    Node children[8];
    const int n = Children(s, node, depth, children, nodes);
    for (int i = 0; i < n; ++i) Branch(s, children[i], depth - 1, best, nodes);
}

// The roots on the coarsest max grid, one per 2^depth box, best bound first; then the DFS.
void BranchAndBound(const YawSearch& s, std::atomic<std::uint64_t>& best, std::int64_t& nodes) {
    const Lattice& L = s.L;
    const int depth = s.g.depth();
    const int step = 1 << depth;
    std::vector<Node> roots;
    for (int dx = -L.wx; dx <= L.wx; dx += step)
        for (int dy = -L.wx; dy <= L.wx; dy += step)
            for (int dz = -L.wz; dz <= L.wz; dz += step) {
                roots.push_back({dx, dy, dz, s.Bound(depth, dx, dy, dz, step)});
                ++nodes;
            }
    std::sort(roots.begin(), roots.end(),
              [](const Node& p, const Node& q) { return p.bound > q.bound; });
    for (const Node& n : roots) Branch(s, n, depth, best, nodes);
}

}  // namespace

LatticeBest SearchLattice(const LikelihoodGrid& g, const Lattice& L,
                          const std::vector<Eigen::Vector3f>& scan,
                          const Eigen::Isometry3d& T_guess, bool branch_and_bound) {
    // Seed the incumbent with the guess itself (a lattice candidate): a good prediction prunes
    // most of the tree, and the exhaustive search visits it anyway.
    std::atomic<std::uint64_t> best{0};
    if (branch_and_bound) {
        const YawSearch guess{g, L, 0, CellsAtYaw(g, scan, T_guess, 0.0)};
        best = L.key(guess.Bound(0, 0, 0, 0, 1), L.Index(0, 0, 0, 0));
    }
    std::atomic<std::int64_t> nodes{0};
    tbb::parallel_for(tbb::blocked_range<int>(-L.n_yaw, L.n_yaw + 1), [&](const auto& range) {
        std::int64_t local_nodes = 0;
        for (int j = range.begin(); j != range.end(); ++j) {
            const YawSearch s{g, L, j, CellsAtYaw(g, scan, T_guess, j * L.yaw_step)};
            if (branch_and_bound) {
                BranchAndBound(s, best, local_nodes);
            } else {
                AtomicMax(best, Exhaustive(s, local_nodes));
            }
        }
        nodes += local_nodes;
    });
    return {best.load(), nodes.load()};
}

}  // namespace spanbench::localizer
