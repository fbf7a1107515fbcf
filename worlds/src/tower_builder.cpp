#include "tower_builder.hpp"

#include <algorithm>
#include <cmath>

#include "primitives.hpp"

namespace spanbench::worlds::detail {
namespace {

constexpr double kLegRadius = 0.14;
constexpr double kBraceRadius = 0.05;
constexpr double kArmRadius = 0.08;

struct Frame {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return R * p + t; }
};

// Half-width of the square body at height z (tapers from the base to the waist).
double HalfWidth(const WorldRecipe& r, double z, double z_waist) {
    const double b0 = 0.5 * r.base_width_m;
    const double bw = std::max(0.9, 0.1 * r.base_width_m);
    if (z >= z_waist) return bw;
    return b0 + (bw - b0) * z / z_waist;
}

void Beam(Mesh& m, const Frame& f, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
          int id) {
    AddPrism(m, f(a), f(b), r, 4, Label::kTower, id);
}

// Body: four legs, horizontal struts and X bracing on the four faces, panel by panel.
void BuildBody(const WorldRecipe& r, const Frame& f, double z_waist, double z_top, int id,
               Mesh& m) {
    std::vector<double> levels;
    const int n_low = std::max(3, static_cast<int>(std::round(z_waist / 4.0)));
    for (int i = 0; i <= n_low; ++i) levels.push_back(z_waist * i / n_low);
    const int n_high = std::max(1, static_cast<int>(std::round((z_top - z_waist) / 3.0)));
    for (int i = 1; i <= n_high; ++i) levels.push_back(z_waist + (z_top - z_waist) * i / n_high);
    const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
    auto corner = [&](int k, double z) {
        const double w = HalfWidth(r, z, z_waist);
        return Eigen::Vector3d(sx[k] * w, sy[k] * w, z);
    };
    for (std::size_t l = 0; l + 1 < levels.size(); ++l) {
        const double z0 = levels[l], z1 = levels[l + 1];
        for (int k = 0; k < 4; ++k) {
            const int n = (k + 1) % 4;
            Beam(m, f, corner(k, z0), corner(k, z1), kLegRadius, id);
            Beam(m, f, corner(k, z1), corner(n, z1), kBraceRadius, id);
            Beam(m, f, corner(k, z0), corner(n, z1), kBraceRadius, id);
            Beam(m, f, corner(n, z0), corner(k, z1), kBraceRadius, id);
        }
    }
}

// A cross-arm truss from the body face to the tip at |y| = tip, on side sign (+1 left).
void BuildArm(const WorldRecipe& r, const Frame& f, double z, double tip, double sign,
              double z_waist, int id, Mesh& m) {
    const double w = HalfWidth(r, z, z_waist);
    const double depth = 0.5, rise = std::max(1.0, 0.25 * r.phase_spacing_m);
    const Eigen::Vector3d tip_pt(0.0, sign * tip, z);
    const Eigen::Vector3d top_root(0.0, sign * w, z + rise);
    for (double x : {-depth, depth}) {
        const Eigen::Vector3d root(x, sign * w, z);
        Beam(m, f, root, tip_pt, kArmRadius, id);
        Beam(m, f, top_root, tip_pt, kArmRadius, id);
        for (int i = 1; i <= 2; ++i) {  // diagonals from the bottom chord to the top chord
            const double t = i / 3.0;
            Beam(m, f, root + t * (tip_pt - root), top_root + t * (tip_pt - top_root), kBraceRadius,
                 id);
        }
    }
    Beam(m, f, {-depth, sign * w, z}, {depth, sign * w, z}, kBraceRadius, id);
}

// Insulator string: a rod with sheds (discs) every 0.25 m, from top to bottom (world frame).
void BuildString(const Eigen::Vector3d& top, const Eigen::Vector3d& bottom, int id, Mesh& m) {
    AddPrism(m, top, bottom, 0.03, 6, Label::kInsulator, id);
    const double len = (bottom - top).norm();
    const Eigen::Vector3d axis = (bottom - top) / len;
    const int discs = std::max(2, static_cast<int>(len / 0.25));
    for (int i = 1; i < discs; ++i) {
        const Eigen::Vector3d c = top + axis * (len * i / discs);
        AddPrism(m, c - 0.02 * axis, c + 0.02 * axis, 0.13, 8, Label::kInsulator, id);
    }
}

// Jumper of a tension tower: a short sagging loop joining the two string ends below the arm.
void BuildJumper(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Mesh& m) {
    constexpr int kSegments = 8;
    const double dip = 1.0 + 0.3 * (b - a).norm();
    auto at = [&](int i) {
        const double t = static_cast<double>(i) / kSegments;
        return Eigen::Vector3d(a + t * (b - a) -
                               Eigen::Vector3d::UnitZ() * 4.0 * dip * t * (1 - t));
    };
    for (int i = 0; i < kSegments; ++i) {  // instance -1: a jumper belongs to no span wire
        AddPrism(m, at(i), at(i + 1), radius, 6, Label::kConductor, -1);
    }
}

}  // namespace

std::vector<PhaseSlot> PhaseSlots(const WorldRecipe& r, double h) {
    const double ps = r.phase_spacing_m;
    const double z1 = h - 0.9 * ps;  // highest arm
    if (r.layout == "donau") {       // two phases up, four down
        return {{1.2 * ps, z1},       {-1.2 * ps, z1},     {0.7 * ps, z1 - ps},
                {-0.7 * ps, z1 - ps}, {1.7 * ps, z1 - ps}, {-1.7 * ps, z1 - ps}};
    }
    if (r.layout == "barrel") {  // three levels, one phase a side each
        return {{0.9 * ps, z1},       {-0.9 * ps, z1},         {1.3 * ps, z1 - ps},
                {-1.3 * ps, z1 - ps}, {1.0 * ps, z1 - 2 * ps}, {-1.0 * ps, z1 - 2 * ps}};
    }
    // delta, single circuit: two phases on the lower arm, one above.
    return {{1.0 * ps, z1 - ps}, {-1.0 * ps, z1 - ps}, {0.9 * ps, z1}};
}

std::vector<Eigen::Vector3d> PeakTips(const WorldRecipe& r, double h) {
    if (r.shield_wires == 0) return {};
    if (r.shield_wires == 1) return {Eigen::Vector3d(0.0, 0.0, h)};
    const double y = 0.8 * r.phase_spacing_m;
    return {Eigen::Vector3d(0.0, y, h), Eigen::Vector3d(0.0, -y, h)};
}

std::vector<Eigen::Vector2d> BundleOffsets(int bundle, double s) {
    switch (bundle) {
        case 1:
            return {{0.0, 0.0}};
        case 2:
            return {{0.5 * s, 0.0}, {-0.5 * s, 0.0}};
        case 3:
            return {{0.5 * s, 0.0}, {-0.5 * s, 0.0}, {0.0, -0.866 * s}};
        default:
            return {
                {0.5 * s, 0.5 * s}, {-0.5 * s, 0.5 * s}, {-0.5 * s, -0.5 * s}, {0.5 * s, -0.5 * s}};
    }
}

void BuildTower(const WorldRecipe& r, const Eigen::Vector2d& dir_back,
                const Eigen::Vector2d& dir_fwd, Tower& tower, Mesh& m) {
    const double h = tower.height_m;
    Frame f{Eigen::AngleAxisd(tower.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), tower.base};
    const std::vector<PhaseSlot> slots = PhaseSlots(r, h);
    double z_low = h, z_high = 0.0;
    for (const auto& s : slots) {
        z_low = std::min(z_low, s.z_arm);
        z_high = std::max(z_high, s.z_arm);
    }
    const double z_waist = z_low - 0.5 * r.phase_spacing_m;
    BuildBody(r, f, z_waist, z_high, tower.id, m);

    // Cross-arms: one per (height, side), reaching the outermost slot.
    std::vector<std::pair<double, double>> arms;  // (z, signed tip)
    for (const auto& s : slots) {
        auto it = std::find_if(arms.begin(), arms.end(), [&](const auto& a) {
            return a.first == s.z_arm && (a.second > 0) == (s.y > 0);
        });
        if (it == arms.end()) {
            arms.emplace_back(s.z_arm, s.y);
        } else if (std::abs(s.y) > std::abs(it->second)) {
            it->second = s.y;
        }
    }
    for (const auto& [z, tip] : arms) {
        BuildArm(r, f, z, std::abs(tip) + 0.3, tip > 0 ? 1.0 : -1.0, z_waist, tower.id, m);
    }

    // Peaks: a mast from the corners of the body top to each shield-wire tip.
    const double bw = HalfWidth(r, z_high, z_waist);
    const std::vector<Eigen::Vector3d> tips = PeakTips(r, h);
    for (std::size_t i = 0; i < tips.size(); ++i) {
        for (double sx : {-1.0, 1.0}) {
            for (double sy : {-1.0, 1.0}) {
                Beam(m, f, Eigen::Vector3d(sx * bw, sy * bw, z_high), tips[i], kArmRadius,
                     tower.id);
            }
        }
        for (int side = 0; side < 2; ++side) {
            tower.attachments.push_back({-1, static_cast<int>(i), side, f(tips[i]), f(tips[i])});
        }
    }

    // Insulator strings and the conductor clamps at their ends.
    const std::vector<Eigen::Vector2d> bundle = BundleOffsets(r.bundle, r.bundle_spacing_m);
    for (std::size_t p = 0; p < slots.size(); ++p) {
        const Eigen::Vector3d top = f({0.0, slots[p].y, slots[p].z_arm});
        Eigen::Vector3d ends[2] = {top, top};
        for (int side = 0; side < 2; ++side) {
            const Eigen::Vector2d dir = side == 0 ? dir_back : dir_fwd;
            if (dir.squaredNorm() == 0.0) continue;  // dead end: no span on this side
            Eigen::Vector3d end, across;
            if (tower.tension) {  // string along the conductor
                end = top + r.insulator_length_m * Eigen::Vector3d(dir.x(), dir.y(), 0.0);
                // Left of the direction of travel (tower 0 → n), as for suspension towers.
                const Eigen::Vector2d travel = side == 0 ? Eigen::Vector2d(-dir) : dir;
                across = Eigen::Vector3d(-travel.y(), travel.x(), 0.0);
            } else {  // suspension: hanging vertically, shared by both spans
                end = top - Eigen::Vector3d(0.0, 0.0, r.insulator_length_m);
                across = f.R * Eigen::Vector3d::UnitY();
            }
            if (tower.tension || side == 0 || dir_back.squaredNorm() == 0.0) {
                BuildString(top, end, tower.id, m);
            }
            for (std::size_t k = 0; k < bundle.size(); ++k) {
                const Eigen::Vector3d clamp =
                    end + across * bundle[k].x() + Eigen::Vector3d::UnitZ() * bundle[k].y();
                tower.attachments.push_back(
                    {static_cast<int>(p), static_cast<int>(k), side, clamp, top});
            }
            ends[side] = end;
        }
        if (tower.tension && dir_back.squaredNorm() > 0.0 && dir_fwd.squaredNorm() > 0.0) {
            BuildJumper(ends[0], ends[1], 0.5 * LookUpConductor(r.conductor).diameter_m, m);
        }
    }
}

}  // namespace spanbench::worlds::detail
