// Local ground height and tower footprints for the wire/tower separation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "map_builder_steps.hpp"

namespace spanbench::localizer {
namespace {

using Cell = std::pair<int, int>;

Cell CellOf(float x, float y, double size) {
    return {int(std::floor(x / size)), int(std::floor(y / size))};
}

}  // namespace

std::vector<float> HeightAboveGround(const std::vector<Eigen::Vector3f>& points,
                                     const ShapeOf& shape_of, const MapBuildConfig& c) {
    constexpr int kTries = 32;  // the lowest points of a cell that may be the ground
    std::map<Cell, std::vector<int>> cells;
    for (std::size_t i = 0; i < points.size(); ++i) {
        cells[CellOf(points[i].x(), points[i].y(), c.ground_cell_m)].push_back(int(i));
    }
    std::map<Cell, float> lowest;
    for (auto& [cell, idx] : cells) {
        const auto by_z = [&](int a, int b) { return points[a].z() < points[b].z(); };
        const std::size_t n = std::min<std::size_t>(idx.size(), kTries);
        std::partial_sort(idx.begin(), idx.begin() + n, idx.end(), by_z);
        for (std::size_t k = 0; k < n; ++k) {
            if (shape_of(points[idx[k]]) != kSurface) continue;
            lowest.emplace(cell, points[idx[k]].z());
            break;
        }
    }
    std::vector<float> h(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Cell k = CellOf(points[i].x(), points[i].y(), c.ground_cell_m);
        float g = std::numeric_limits<float>::infinity();
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
                const auto it = lowest.find({k.first + dx, k.second + dy});
                if (it != lowest.end()) g = std::min(g, it->second);
            }
        h[i] = std::isfinite(g) ? std::max(0.0f, points[i].z() - g)
                                : std::numeric_limits<float>::infinity();
    }
    return h;
}

LowestAround::LowestAround(const std::vector<Eigen::Vector3f>& points, double cell_m)
    : cell_m_(cell_m) {
    for (const auto& p : points) {
        const auto [it, fresh] = lowest_.emplace(CellOf(p.x(), p.y(), cell_m_), p.z());
        if (!fresh) it->second = std::min(it->second, p.z());
    }
}

float LowestAround::HeightOver(const Eigen::Vector3f& p) const {
    const Cell k = CellOf(p.x(), p.y(), cell_m_);
    float g = p.z();
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
            const auto it = lowest_.find({k.first + dx, k.second + dy});
            if (it != lowest_.end()) g = std::min(g, it->second);
        }
    return p.z() - g;
}

TowerMask::TowerMask(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& height,
                     const ShapeOf& shape_of, const MapBuildConfig& c) {
    // Where no ground was seen, a column stands on the lowest point around it (a tower's
    // lowest steel): the heights of towers whose base lies out of the sensor's reach.
    const LowestAround lowest(points, c.ground_cell_m);
    const auto column_height = [&](std::size_t i) {
        return std::isfinite(height[i]) ? height[i] : lowest.HeightOver(points[i]);
    };
    // Occupied height bins per column, counted from 1 m above ground.
    std::map<Cell, std::vector<bool>> bins;
    std::map<Cell, Eigen::Vector2f> z_range;  // column -> (ground, highest point) [m]
    for (std::size_t i = 0; i < points.size(); ++i) {
        const float h = column_height(i);
        if (h < 1.0f) continue;
        const Cell cell = CellOf(points[i].x(), points[i].y(), c.column_cell_m);
        const Eigen::Vector2f z(points[i].z() - h, points[i].z());
        const auto [it, fresh] = z_range.emplace(cell, z);
        if (!fresh)
            it->second =
                Eigen::Vector2f(std::min(it->second[0], z[0]), std::max(it->second[1], z[1]));
        auto& b = bins[cell];
        const std::size_t k = std::size_t((h - 1.0f) / c.column_bin_m);
        if (b.size() <= k) b.resize(k + 1, false);
        b[k] = true;
    }
    // Occupied, not spanned, height: two stacked conductors sharing a column (2 bins each,
    // 6 m apart) span 8 bins half full, and are no tower.
    const auto fills = [&c](const std::vector<bool>& b, float* top) {
        int lo = -1, hi = -1, n = 0;
        for (int k = 0; k < int(b.size()); ++k) {
            if (!b[k]) continue;
            if (lo < 0) lo = k;
            hi = k;
            ++n;
        }
        *top = float(1.0 + (hi + 1) * c.column_bin_m);
        return n * c.column_bin_m >= c.column_min_extent_m &&
               n >= c.column_min_fill * (hi - lo + 1);
    };
    std::map<Cell, float> filled;  // column -> top [m above ground]
    for (const auto& [cell, b] : bins) {
        float top = 0.0f;
        if (fills(b, &top)) filled[cell] = top;
    }
    // The columns that fill, counted again without their wire-like points: three conductors
    // stacked 4 m apart, each across a bin boundary, fill 6 of 10 bins, and are no tower
    // either. Only these columns' points are classified (the PCA is the cost).
    std::map<Cell, std::vector<bool>> structure;
    for (const auto& [cell, top] : filled) structure[cell];
    for (std::size_t i = 0; i < points.size(); ++i) {
        const float h = column_height(i);
        if (h < 1.0f) continue;
        const auto it = structure.find(CellOf(points[i].x(), points[i].y(), c.column_cell_m));
        if (it == structure.end()) continue;
        const std::size_t k = std::size_t((h - 1.0f) / c.column_bin_m);
        auto& b = it->second;
        if (k < b.size() && b[k]) continue;  // bin already occupied by structure
        if (shape_of(points[i]) == kWireLike) continue;
        if (b.size() <= k) b.resize(k + 1, false);
        b[k] = true;
    }
    for (const auto& [cell, b] : structure) {
        float top = 0.0f;
        if (!fills(b, &top)) filled.erase(cell);
    }
    // Connected groups of filled columns (8-neighbourhood), one box each.
    std::map<Cell, bool> seen;
    for (const auto& [start, unused] : filled) {
        if (seen[start]) continue;
        std::vector<Cell> stack{start};
        seen[start] = true;
        Box box{Eigen::Vector4f(1e30f, 1e30f, -1e30f, -1e30f), 0.0f,
                Eigen::Vector2f(1e30f, -1e30f)};
        while (!stack.empty()) {
            const Cell k = stack.back();
            stack.pop_back();
            Eigen::Vector4f& r = box.xy;
            r[0] = std::min(r[0], float(k.first * c.column_cell_m));
            r[1] = std::min(r[1], float(k.second * c.column_cell_m));
            r[2] = std::max(r[2], float((k.first + 1) * c.column_cell_m));
            r[3] = std::max(r[3], float((k.second + 1) * c.column_cell_m));
            box.top = std::max(box.top, filled.at(k));
            box.z[0] = std::min(box.z[0], z_range.at(k)[0]);
            box.z[1] = std::max(box.z[1], z_range.at(k)[1]);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy) {
                    const Cell n{k.first + dx, k.second + dy};
                    if (filled.count(n) && !seen[n]) {
                        seen[n] = true;
                        stack.push_back(n);
                    }
                }
        }
        const float m = float(c.tower_margin_m);
        box.xy += Eigen::Vector4f(-m, -m, m, m);
        box.top += m;
        boxes_.push_back(box);
    }
    MergeTouching();
}

// A lattice tower's legs and faces are joined by diagonals and cross-arms that fill no column:
// its filled columns form several groups (measured: 14 boxes over one 18 m suspension tower).
// Groups whose margined boxes touch or overlap are one structure.
void TowerMask::MergeTouching() {
    const auto touch = [](const Box& a, const Box& b) {
        return a.xy[0] <= b.xy[2] && b.xy[0] <= a.xy[2] && a.xy[1] <= b.xy[3] && b.xy[1] <= a.xy[3];
    };
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < boxes_.size(); ++i) {
            for (std::size_t j = i + 1; j < boxes_.size(); ++j) {
                if (!touch(boxes_[i], boxes_[j])) continue;
                Box& a = boxes_[i];
                const Box& b = boxes_[j];
                a.xy = Eigen::Vector4f(std::min(a.xy[0], b.xy[0]), std::min(a.xy[1], b.xy[1]),
                                       std::max(a.xy[2], b.xy[2]), std::max(a.xy[3], b.xy[3]));
                a.top = std::max(a.top, b.top);
                a.z = Eigen::Vector2f(std::min(a.z[0], b.z[0]), std::max(a.z[1], b.z[1]));
                boxes_.erase(boxes_.begin() + std::ptrdiff_t(j));
                merged = true;
                --j;
            }
        }
    }
}

std::vector<TowerBox> TowerMask::Boxes() const {
    std::vector<TowerBox> out;
    for (const Box& b : boxes_) {
        out.push_back(
            {Eigen::Vector3f(b.xy[0], b.xy[1], b.z[0]), Eigen::Vector3f(b.xy[2], b.xy[3], b.z[1])});
    }
    return out;
}

bool TowerMask::Contains(float x, float y, float height) const {
    for (const Box& box : boxes_) {
        const Eigen::Vector4f& b = box.xy;
        if (x >= b[0] && y >= b[1] && x <= b[2] && y <= b[3] && height <= box.top) return true;
    }
    return false;
}

bool TowerMask::Crosses(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float height) const {
    const float len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / 0.5f)));
    for (int i = 0; i <= n; ++i) {
        const Eigen::Vector2f p = a + (b - a) * (float(i) / n);
        if (Contains(p.x(), p.y(), height)) return true;
    }
    return false;
}

}  // namespace spanbench::localizer
