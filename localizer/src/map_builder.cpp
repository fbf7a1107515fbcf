// BuildPriorMap: separation, clustering and Sec. III-B reconstruction of every wire.
#include "spanbench/localizer/map_builder.hpp"

#include "map_builder_steps.hpp"
#include "spanbench/localizer/cloud.hpp"

namespace spanbench::localizer {

MapBuildResult BuildPriorMap(const std::vector<Eigen::Vector3f>& points, const MapBuildConfig& c) {
    MapBuildResult out;
    out.is_wire.assign(points.size(), 0);
    out.wire_index.assign(points.size(), -1);
    const std::vector<float> height = HeightAboveGround(points, c);
    const TowerMask mask(points, height, c);
    const std::vector<std::uint8_t> candidate = WireCandidates(points, height, mask, c);
    for (const std::vector<int>& group : ClusterWires(points, candidate, mask, c)) {
        if (int(group.size()) < c.min_wire_points) {
            ++out.rejected_clusters;
            continue;
        }
        std::vector<Eigen::Vector3d> pts;
        for (int i : group) pts.push_back(points[i].cast<double>());
        const WireFitResult fit = FitWire(pts, c.fit);  // Eq. (1)-(7)
        if (!fit.ok || fit.model.curve_b.x() - fit.model.curve_a.x() < c.min_wire_length_m) {
            ++out.rejected_clusters;
            continue;
        }
        for (int i : group) {
            out.is_wire[i] = 1;
            out.wire_index[i] = int(out.map.wires.size());
        }
        out.wire_points += group.size();
        out.map.wires.push_back(fit.model);
    }
    out.raw_wire_bytes = 12 * out.wire_points;
    std::vector<Eigen::Vector3f> rest;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!out.is_wire[i]) rest.push_back(points[i]);
    }
    out.map.towers = VoxelDownsample(rest, c.tower_voxel_m);
    out.map.voxel_m = c.tower_voxel_m;
    return out;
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
