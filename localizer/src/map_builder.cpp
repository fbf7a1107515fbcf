// BuildPriorMap: separation, clustering and Sec. III-B reconstruction of every wire.
#include "spanbench/localizer/map_builder.hpp"

#include <optional>

#include "map_builder_steps.hpp"
#include "spanbench/localizer/cloud.hpp"

namespace spanbench::localizer {
namespace {

bool Inside(const TowerBox& b, const Eigen::Vector3f& p) {
    return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
}

// The non-wire cloud: every mapping point but the mapped wires' (full: ground, trees, towers
// and residue), or the towers' points above the ground (paper, Sec. III: the tower cloud
// without wires, ground, trees and residue).
// Paper: a point's height over the lowest point of the 3x3 tower columns around it too, so the
// ground at a tower's feet stays out where no ground cell was found (a grazing view: measured,
// a third of a tower's cloud was terrain under an autopilot's straight mapping flight).
std::vector<Eigen::Vector3f> NonWireCloud(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<float>& height, const MapBuildResult& r,
                                          const MapBuildConfig& c, MapContent content) {
    std::optional<LowestAround> lowest;
    if (content == MapContent::kPaper) lowest.emplace(points, c.column_cell_m);
    std::vector<Eigen::Vector3f> rest;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (r.is_wire[i]) continue;
        if (content == MapContent::kPaper) {
            if (height[i] < c.min_tower_point_height_m) continue;
            bool tower = false;
            for (const TowerBox& b : r.map.tower_boxes) tower = tower || Inside(b, points[i]);
            if (!tower) continue;
            if (lowest->HeightOver(points[i]) < c.min_tower_point_height_m) continue;
        }
        rest.push_back(points[i]);
    }
    return VoxelDownsample(rest, c.tower_voxel_m);
}

// The raw points of the mapped wires (full only; the paper stores the fitted curves alone).
std::vector<Eigen::Vector3f> WireCloud(const std::vector<Eigen::Vector3f>& points,
                                       const MapBuildResult& r, const MapBuildConfig& c,
                                       MapContent content) {
    if (content == MapContent::kPaper) return {};
    std::vector<Eigen::Vector3f> wire;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (r.is_wire[i]) wire.push_back(points[i]);
    }
    return VoxelDownsample(wire, c.tower_voxel_m);
}

}  // namespace

MapBuildResult BuildPriorMap(const std::vector<Eigen::Vector3f>& points, const MapBuildConfig& c) {
    return std::move(BuildPriorMaps(points, c, {c.content}).front());
}

std::vector<MapBuildResult> BuildPriorMaps(const std::vector<Eigen::Vector3f>& points,
                                           const MapBuildConfig& c,
                                           const std::vector<MapContent>& contents) {
    MapBuildResult out;
    out.is_wire.assign(points.size(), 0);
    out.wire_index.assign(points.size(), -1);
    const ShapeOf shape_of(points, c);
    const std::vector<float> height = HeightAboveGround(points, shape_of, c);
    const TowerMask mask(points, height, shape_of, c);
    const std::vector<TowerBox> boxes = mask.Boxes();
    std::vector<int> box_used(boxes.size(), -1);  // -> index into map.tower_boxes
    const std::vector<std::uint8_t> candidate = WireCandidates(points, height, mask, c);
    const auto fit = [&](const std::vector<int>& group, WireFitResult* f) {
        if (int(group.size()) < c.min_wire_points) return false;
        std::vector<Eigen::Vector3d> pts;
        for (int i : group) pts.push_back(points[i].cast<double>());
        *f = FitWire(pts, c.fit);  // Eq. (1)-(7)
        return f->ok && f->model.curve_b.x() - f->model.curve_a.x() >= c.min_wire_length_m;
    };
    for (const std::vector<int>& bundle : ClusterWires(points, candidate, mask, c)) {
        WireFitResult f;
        if (!fit(bundle, &f)) {
            ++out.rejected_clusters;
            continue;
        }
        for (std::vector<int> group : SplitBundle(points, bundle, f.model, c)) {
            if (!fit(group, &f)) {
                ++out.rejected_clusters;
                continue;
            }
            // Each trim refits, and the refit no longer bends towards the string's remainder.
            bool fitted = true;
            for (int round = 0; round < 3 && fitted; ++round) {
                std::vector<int> conductor = TrimStringEnds(points, group, f.model, c);
                if (conductor.size() == group.size()) break;
                group = std::move(conductor);
                fitted = fit(group, &f);
            }
            if (!fitted) {
                ++out.rejected_clusters;
                continue;
            }
            const std::pair<int, int> towers = SpannedTowers(f.model, boxes, c);
            if (towers.first < 0 && towers.second < 0) {
                ++out.rejected_fragments;
                continue;
            }
            for (int b : {towers.first, towers.second}) {
                if (b < 0 || box_used[b] >= 0) continue;
                box_used[b] = int(out.map.tower_boxes.size());
                out.map.tower_boxes.push_back(boxes[b]);
            }
            for (int i : group) {
                out.is_wire[i] = 1;
                out.wire_index[i] = int(out.map.wires.size());
            }
            out.wire_points += group.size();
            out.map.wires.push_back(f.model);
        }
    }
    out.raw_wire_bytes = 12 * out.wire_points;
    out.map.voxel_m = c.tower_voxel_m;
    std::vector<MapBuildResult> maps;
    for (const MapContent content : contents) {
        maps.push_back(out);
        MapBuildResult& m = maps.back();
        m.map.towers = NonWireCloud(points, height, out, c, content);
        m.map.wire_points = WireCloud(points, out, c, content);
        m.map.content = content;
    }
    return maps;
}

SeparationScore ScoreSeparation(const std::vector<std::uint8_t>& predicted,
                                const std::vector<std::uint8_t>& truth) {
    SeparationScore s;
    for (std::size_t i = 0; i < predicted.size() && i < truth.size(); ++i) {
        if (predicted[i] && truth[i]) ++s.true_positive;
        if (predicted[i] && !truth[i]) ++s.false_positive;
        if (!predicted[i] && truth[i]) ++s.false_negative;
    }
    const double tp = double(s.true_positive);
    s.precision = tp + s.false_positive > 0 ? tp / (tp + s.false_positive) : 0.0;
    s.recall = tp + s.false_negative > 0 ? tp / (tp + s.false_negative) : 0.0;
    return s;
}

}  // namespace spanbench::localizer
