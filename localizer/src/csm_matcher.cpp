// Exhaustive and branch-and-bound correlative search over (x, y, z, yaw), Olson 2009 and
// Cartographer's fast correlative matcher: both return the same optimum, ties broken towards
// the smallest candidate index, because candidates are compared by one packed key. The score
// less the motion prior's penalty is maximized; a node's bound adds the prior's maximum over
// its box (the penalty is separable and grows with |offset|, so that is its value at the box
// point nearest the guess), which keeps the search exact.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "likelihood_grid.hpp"
#include "spanbench/localizer/csm.hpp"
#include "spanbench/localizer/motion.hpp"
#include "spatial_hash.hpp"

namespace spanbench::localizer {
namespace {

// Packs (score >= 0, index) so that a larger key is better: higher score, then smaller index.
struct KeyCodec {
    int index_bits = 40;
    std::uint64_t mask() const { return (std::uint64_t(1) << index_bits) - 1; }
    std::uint64_t operator()(std::int64_t score, std::int64_t index) const {
        return (std::uint64_t(score) << index_bits) | (mask() - std::uint64_t(index));
    }
    std::int64_t Score(std::uint64_t key) const { return std::int64_t(key >> index_bits); }
    std::int64_t Index(std::uint64_t key) const { return std::int64_t(mask() - (key & mask())); }
};

void AtomicMax(std::atomic<std::uint64_t>& a, std::uint64_t v) {
    std::uint64_t cur = a.load();
    while (cur < v && !a.compare_exchange_weak(cur, v)) {
    }
}

struct Lattice {
    int n_yaw = 0, wx = 0, wz = 0;  // half-widths in steps
    double yaw_step = 0.0;
    // Motion prior: integer penalty per axis offset (index offset + half-width), and the
    // largest total penalty, added back so that every prior-weighted score stays >= 0.
    std::vector<std::int64_t> pen_xy, pen_z, pen_yaw;
    std::int64_t pen_max = 0;
    KeyCodec key;
    int nx() const { return 2 * wx + 1; }
    int nz() const { return 2 * wz + 1; }
    std::int64_t Count() const { return std::int64_t(2 * n_yaw + 1) * nx() * nx() * nz(); }
    std::int64_t Index(int j, int dx, int dy, int dz) const {
        return ((std::int64_t(j + n_yaw) * nx() + (dx + wx)) * nx() + (dy + wx)) * nz() + (dz + wz);
    }
    // pen_max less the smallest penalty over the box [d, d + size) (clipped to the window).
    std::int64_t Prior(int j, int dx, int dy, int dz, int size) const {
        const auto nearest = [size](int lo, int w) {
            return std::max(lo, std::min(0, std::min(lo + size - 1, w)));
        };
        return pen_max - pen_yaw[j + n_yaw] - pen_xy[nearest(dx, wx) + wx] -
               pen_xy[nearest(dy, wx) + wx] - pen_z[nearest(dz, wz) + wz];
    }
};

std::vector<std::int64_t> PenaltyTable(int half_width, double step, double weight) {
    std::vector<std::int64_t> t;
    for (int d = -half_width; d <= half_width; ++d)
        t.push_back(std::llround(weight * step * step * d * d));
    return t;
}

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

constexpr double kFlatRatio = 0.05;  // eigenvalue ratio below which an axis counts as flat

struct Node {
    int dx, dy, dz;
    std::int64_t bound;
};

// Depth-first branch-and-bound below one node of one yaw (Cartographer's DFS, children sorted
// by bound). A node is pruned when even its bound with its smallest index cannot beat `best`.
void Branch(const LikelihoodGrid& g, const std::vector<Eigen::Vector3i>& cells, const Lattice& L,
            int j, const Node& node, int depth, std::atomic<std::uint64_t>& best,
            std::int64_t& nodes) {
    const std::uint64_t key = L.key(node.bound, L.Index(j, node.dx, node.dy, node.dz));
    if (key <= best.load()) return;
    if (depth == 0) {
        AtomicMax(best, key);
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
                children[n++] = {x, y, z,
                                 Score(g, cells, depth - 1, x, y, z) + L.Prior(j, x, y, z, h)};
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

// Sub-cell refinement of the lattice optimum: Gauss-Newton steps over (x, y, z, yaw) on the
// Gaussian-weighted point-to-nearest-reference cost that the blurred likelihood grid samples
// (the grid itself is piecewise linear between cell centres, so its optimum sticks to the cell
// phase of planar structure such as the ground). Kept within one lattice step of the optimum.
// The motion prior adds prior_per_m2 * |t - t_prior|^2 in normalized-score units: near the
// optimum a point loses |e|^2 / (2 sigma^2) of its normalized score.
Eigen::Isometry3d Refine(const SpatialHash& ref, const std::vector<Eigen::Vector3f>& ref_pts,
                         const std::vector<Eigen::Matrix3f>& ref_proj,
                         const std::vector<Eigen::Vector3f>& scan, const Eigen::Isometry3d& T0,
                         double sigma, double max_shift_m, double max_yaw, bool refine_yaw,
                         const Eigen::Vector3d& t_prior, double prior_per_m2) {
    const std::size_t stride = std::max<std::size_t>(1, scan.size() / 2000);
    const double radius = 3.0 * sigma, inv2s2 = 1.0 / (2.0 * sigma * sigma);
    Eigen::Isometry3d T = T0;
    for (int it = 0; it < 6; ++it) {
        Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
        Eigen::Vector4d b = Eigen::Vector4d::Zero();
        double used = 0.0;
        for (std::size_t i = 0; i < scan.size(); i += stride) {
            const Eigen::Vector3d q = T * scan[i].cast<double>();
            double best = radius * radius;
            int nn = -1;
            ref.ForEachNear(q.cast<float>(), radius, [&](int j) {
                const double d2 = (ref_pts[j].cast<double>() - q).squaredNorm();
                if (d2 < best) best = d2, nn = j;
            });
            if (nn < 0) continue;
            used += 1.0;
            // Point-to-line / point-to-plane where the reference is linear / planar: the
            // residual along a wire or a plane carries only the scan's own sampling pattern.
            const Eigen::Matrix3d P = ref_proj.empty()
                                          ? Eigen::Matrix3d(Eigen::Matrix3d::Identity())
                                          : Eigen::Matrix3d(ref_proj[nn].cast<double>());
            const Eigen::Vector3d e = P * (q - ref_pts[nn].cast<double>());
            const double w = std::exp(-e.squaredNorm() * inv2s2);  // Welsch weight
            Eigen::Matrix<double, 3, 4> J;
            J.leftCols<3>() = P;
            const Eigen::Vector3d arm = q - T.translation();
            J.col(3) = P * Eigen::Vector3d(-arm.y(), arm.x(), 0.0);  // d q / d yaw about world z
            H += w * J.transpose() * J;
            b -= w * J.transpose() * e;
        }
        if (H(0, 0) <= 0.0) break;
        const double lambda = 2.0 * sigma * sigma * used * prior_per_m2;
        H.topLeftCorner<3, 3>() += lambda * Eigen::Matrix3d::Identity();
        b.head<3>() -= lambda * (T.translation() - t_prior);
        if (!refine_yaw) H.row(3).setZero(), H.col(3).setZero(), H(3, 3) = 1.0, b[3] = 0.0;
        const Eigen::Vector4d d = H.ldlt().solve(b);
        if (!d.allFinite()) break;
        const Eigen::Matrix3d Rz =
            Eigen::AngleAxisd(d[3], Eigen::Vector3d::UnitZ()).toRotationMatrix();
        T.linear() = Rz * T.linear();
        T.translation() += d.head<3>();
        if (d.head<3>().norm() < 1e-4 && std::abs(d[3]) < 1e-6) break;
    }
    const Eigen::Vector3d shift = T.translation() - T0.translation();
    const double yaw = Eigen::AngleAxisd(T.linear() * T0.linear().transpose()).angle();
    if (shift.cwiseAbs().maxCoeff() > max_shift_m || yaw > max_yaw) return T0;
    return T;
}

// Per reference point, the residual projector from the principal axes of its neighbours within
// radius_m: I - u u^T on a line (u its direction), n n^T on a plane, else I. Empty if radius 0.
std::vector<Eigen::Matrix3f> StructureProjectors(const std::vector<Eigen::Vector3f>& pts,
                                                 double radius_m) {
    std::vector<Eigen::Matrix3f> out;
    if (radius_m <= 0.0) return out;
    const SpatialHash hash(pts, radius_m);
    out.assign(pts.size(), Eigen::Matrix3f::Identity());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
        int n = 0;
        hash.ForEachNear(pts[i], radius_m, [&](int j) {
            const Eigen::Vector3d p = pts[j].cast<double>();
            mean += p, second += p * p.transpose(), ++n;
        });
        if (n < 3) continue;
        mean /= n;
        const Eigen::Matrix3d cov = second / n - mean * mean.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // ascending
        const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);
        if (ev[1] < kFlatRatio * ev[2]) {
            const Eigen::Vector3d u = es.eigenvectors().col(2);
            out[i] = (Eigen::Matrix3d::Identity() - u * u.transpose()).cast<float>();
        } else if (ev[0] < kFlatRatio * ev[1]) {
            const Eigen::Vector3d nrm = es.eigenvectors().col(0);
            out[i] = (nrm * nrm.transpose()).cast<float>();
        }
    }
    return out;
}

}  // namespace

CsmConfig LoadCsmConfig(config::Reader& r, const CsmConfig& defaults) {
    CsmConfig c = defaults;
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
    r.Optional("search_voxel_m", &c.search_voxel_m);
    r.Check(c.search_voxel_m >= 0.0 && c.search_voxel_m <= 10.0, "search_voxel_m", "in [0, 10]");
    r.Optional("branch_and_bound", &c.branch_and_bound);
    r.Optional("refine", &c.refine);
    r.Optional("refine_yaw", &c.refine_yaw);
    r.Optional("refine_structure_radius_m", &c.refine_structure_radius_m);
    r.Check(c.refine_structure_radius_m >= 0.0 && c.refine_structure_radius_m <= 10.0,
            "refine_structure_radius_m", "in [0, 10]");
    r.Optional("prior_weight_per_m2", &c.prior_weight_per_m2);
    r.Check(c.prior_weight_per_m2 >= 0.0 && c.prior_weight_per_m2 <= 100.0, "prior_weight_per_m2",
            "in [0, 100]");
    r.Optional("prior_weight_per_deg2", &c.prior_weight_per_deg2);
    r.Check(c.prior_weight_per_deg2 >= 0.0 && c.prior_weight_per_deg2 <= 100.0,
            "prior_weight_per_deg2", "in [0, 100]");
    r.Finish();
    return c;
}

CorrelativeMatcher::CorrelativeMatcher(const CsmConfig& config) : config_(config) {}
CorrelativeMatcher::~CorrelativeMatcher() = default;
CorrelativeMatcher::CorrelativeMatcher(CorrelativeMatcher&&) noexcept = default;
CorrelativeMatcher& CorrelativeMatcher::operator=(CorrelativeMatcher&&) noexcept = default;

void CorrelativeMatcher::SetReference(const std::vector<Eigen::Vector3f>& points_map) {
    ref_proj_ = StructureProjectors(points_map, config_.refine_structure_radius_m);
    // Linear structure (wires) is sampled sparsely, at points that move with the sensor: the
    // likelihood grid gets each such point drawn out along its line, so that sliding along
    // the line scores evenly instead of pulling the match back onto the old samples.
    std::vector<Eigen::Vector3f> drawn = points_map;
    const float half = float(config_.refine_structure_radius_m);
    const float step = float(config_.resolution_m) * 0.5f;
    for (std::size_t i = 0; i < ref_proj_.size(); ++i) {
        const Eigen::Matrix3f& P = ref_proj_[i];
        if (std::abs(P.trace() - 2.0f) > 1e-3f) continue;  // not I - u u^T
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(P);
        const Eigen::Vector3f u = es.eigenvectors().col(0);  // eigenvalue 0: the line direction
        for (float s = step; s <= half; s += step) {
            drawn.push_back(points_map[i] + s * u);
            drawn.push_back(points_map[i] - s * u);
        }
    }
    grid_ = std::make_unique<LikelihoodGrid>(drawn, config_.resolution_m, config_.blur_sigma_m,
                                             config_.branch_depth);
    if (grid_->empty()) grid_.reset();
    ref_hash_ = std::make_unique<SpatialHash>(drawn, 3.0 * config_.blur_sigma_m);
    if (!ref_proj_.empty() && config_.refine)
        ref_proj_ = StructureProjectors(drawn, config_.refine_structure_radius_m);
}

CsmMatch CorrelativeMatcher::Match(const std::vector<Eigen::Vector3f>& full_scan,
                                   const Eigen::Isometry3d& T_guess, bool branch_and_bound) const {
    CsmMatch out;
    out.T_map_scan = T_guess;
    // The lattice search runs on a coarser voxel subset; the refinement on every point.
    const std::vector<Eigen::Vector3f> scan = VoxelDownsample(full_scan, config_.search_voxel_m);
    if (!grid_ || scan.empty() || scan.size() > 60000) return out;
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
    // Penalties in score units: 255 per point is a normalized score of 1.
    const double per_unit = 255.0 * double(scan.size());
    L.pen_xy = PenaltyTable(L.wx, res, per_unit * config_.prior_weight_per_m2);
    L.pen_z = PenaltyTable(L.wz, res, per_unit * config_.prior_weight_per_m2);
    L.pen_yaw =
        PenaltyTable(L.n_yaw, L.yaw_step * 180.0 / M_PI, per_unit * config_.prior_weight_per_deg2);
    L.pen_max = 2 * L.pen_xy.front() + L.pen_z.front() + L.pen_yaw.front();
    L.key.index_bits = 1;
    while ((std::int64_t(1) << L.key.index_bits) < L.Count()) ++L.key.index_bits;
    const double max_key_score = per_unit + double(L.pen_max);
    if (L.key.index_bits > 48 || max_key_score >= std::ldexp(1.0, 63 - L.key.index_bits)) {
        return out;  // window or prior too large to pack exactly
    }
    const auto score_at = [&](const std::vector<Eigen::Vector3i>& cells, int j, int dx, int dy,
                              int dz) {
        return Score(g, cells, 0, dx, dy, dz) + L.Prior(j, dx, dy, dz, 1);
    };
    // Seed the incumbent with the guess itself (a lattice candidate): a good prediction prunes
    // most of the tree, and the exhaustive search visits it anyway.
    std::atomic<std::uint64_t> best{
        branch_and_bound
            ? L.key(score_at(CellsAtYaw(g, scan, T_guess, 0.0), 0, 0, 0, 0), L.Index(0, 0, 0, 0))
            : 0};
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
                            local = std::max(local, L.key(score_at(cells, j, dx, dy, dz),
                                                          L.Index(j, dx, dy, dz)));
                            ++local_nodes;
                        }
                AtomicMax(best, local);
                continue;
            }
            std::vector<Node> roots;
            for (int dx = -L.wx; dx <= L.wx; dx += step)
                for (int dy = -L.wx; dy <= L.wx; dy += step)
                    for (int dz = -L.wz; dz <= L.wz; dz += step) {
                        roots.push_back(
                            {dx, dy, dz,
                             Score(g, cells, depth, dx, dy, dz) + L.Prior(j, dx, dy, dz, step)});
                        ++local_nodes;
                    }
            std::sort(roots.begin(), roots.end(),
                      [](const Node& p, const Node& q) { return p.bound > q.bound; });
            for (const Node& n : roots) Branch(g, cells, L, j, n, depth, best, local_nodes);
        }
        nodes += local_nodes;
    });
    const std::uint64_t key = best.load();
    std::int64_t index = L.key.Index(key);
    out.found = true;
    out.candidate = index;
    out.nodes = nodes.load();
    const int dz = int(index % L.nz()) - L.wz;
    index /= L.nz();
    const int dy = int(index % L.nx()) - L.wx;
    index /= L.nx();
    const int dx = int(index % L.nx()) - L.wx;
    const int j = int(index / L.nx()) - L.n_yaw;
    out.score = L.key.Score(key) - L.Prior(j, dx, dy, dz, 1);  // the likelihood alone
    out.normalized_score = double(out.score) / per_unit;
    const Eigen::Vector4d off(dx, dy, dz, j);
    out.T_map_scan.linear() =
        Eigen::AngleAxisd(off.w() * L.yaw_step, Eigen::Vector3d::UnitZ()) * T_guess.linear();
    out.T_map_scan.translation() = T_guess.translation() + res * off.head<3>();
    if (config_.refine) {
        out.T_map_scan =
            Refine(*ref_hash_, ref_hash_->points(), ref_proj_, full_scan, out.T_map_scan,
                   config_.blur_sigma_m, res, L.yaw_step, config_.refine_yaw, T_guess.translation(),
                   config_.prior_weight_per_m2);
    }
    return out;
}

}  // namespace spanbench::localizer
