// Lattice set-up: window half-widths, yaw step, motion-prior penalty tables, key packing.
#include "csm_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace spanbench::localizer {
namespace {

std::vector<std::int64_t> PenaltyTable(int half_width, double step, double weight) {
    std::vector<std::int64_t> t;
    for (int d = -half_width; d <= half_width; ++d)
        t.push_back(std::llround(weight * step * step * d * d));
    return t;
}

// The yaw step that moves the farthest point (horizontally, at least 1 m) by one cell.
double OneCellYawStep(const std::vector<Eigen::Vector3f>& scan, double res) {
    double r_max = 1.0;
    for (const auto& p : scan) r_max = std::max(r_max, static_cast<double>(p.head<2>().norm()));
    return std::acos(std::max(-1.0, 1.0 - res * res / (2.0 * r_max * r_max)));
}

}  // namespace

LatticeOffset Lattice::Offset(std::int64_t index) const {
    LatticeOffset o;
    o.dz = int(index % nz()) - wz;
    index /= nz();
    o.dy = int(index % nx()) - wx;
    index /= nx();
    o.dx = int(index % nx()) - wx;
    o.j = int(index / nx()) - n_yaw;
    return o;
}

std::optional<Lattice> MakeLattice(const CsmConfig& config, double res,
                                   const std::vector<Eigen::Vector3f>& scan) {
    Lattice L;
    L.wx = static_cast<int>(std::ceil(config.window_xy_m / res - 1e-9));
    L.wz = static_cast<int>(std::ceil(config.window_z_m / res - 1e-9));
    L.yaw_step =
        config.yaw_step_deg > 0.0 ? config.yaw_step_deg * M_PI / 180.0 : OneCellYawStep(scan, res);
    const double yaw_window = config.window_yaw_deg * M_PI / 180.0;
    L.n_yaw = static_cast<int>(std::ceil(yaw_window / L.yaw_step - 1e-9));
    // Penalties in score units: 255 per point is a normalized score of 1.
    L.score_unit = 255.0 * double(scan.size());
    L.pen_xy = PenaltyTable(L.wx, res, L.score_unit * config.prior_weight_per_m2);
    L.pen_z = PenaltyTable(L.wz, res, L.score_unit * config.prior_weight_per_m2);
    L.pen_yaw = PenaltyTable(L.n_yaw, L.yaw_step * 180.0 / M_PI,
                             L.score_unit * config.prior_weight_per_deg2);
    L.pen_max = 2 * L.pen_xy.front() + L.pen_z.front() + L.pen_yaw.front();
    L.key.index_bits = 1;
    while ((std::int64_t(1) << L.key.index_bits) < L.Count()) ++L.key.index_bits;
    const double max_key_score = L.score_unit + double(L.pen_max);
    if (L.key.index_bits > 48 || max_key_score >= std::ldexp(1.0, 63 - L.key.index_bits)) {
        return std::nullopt;
    }
    return L;
}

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

}  // namespace spanbench::localizer
