// BuildPriorMap: separation, clustering and Sec. III-B reconstruction of every wire.
#include "spanbench/localizer/map_builder.hpp"

#include "map_builder_steps.hpp"
#include "spanbench/localizer/motion.hpp"

namespace spanbench::localizer {

MapBuildConfig LoadMapBuildConfig(config::Reader& r) {
    MapBuildConfig c;
    const auto positive = [&](const char* key, double* v) {
        r.Optional(key, v);
        r.Check(*v > 0.0, key, "> 0");
    };
    positive("ground_cell_m", &c.ground_cell_m);
    positive("min_wire_height_m", &c.min_wire_height_m);
    positive("column_cell_m", &c.column_cell_m);
    positive("column_bin_m", &c.column_bin_m);
    r.Optional("column_min_fill", &c.column_min_fill);
    r.Check(c.column_min_fill > 0.0 && c.column_min_fill <= 1.0, "column_min_fill", "in (0, 1]");
    positive("column_min_extent_m", &c.column_min_extent_m);
    r.Optional("tower_margin_m", &c.tower_margin_m);
    r.Check(c.tower_margin_m >= 0.0, "tower_margin_m", ">= 0");
    positive("neighbour_radius_m", &c.neighbour_radius_m);
    r.Optional("min_neighbours", &c.min_neighbours);
    r.Check(c.min_neighbours >= 2, "min_neighbours", ">= 2");
    r.Optional("max_neighbours", &c.max_neighbours);
    r.Check(c.max_neighbours >= c.min_neighbours, "max_neighbours", ">= min_neighbours");
    r.Optional("min_linearity", &c.min_linearity);
    r.Check(c.min_linearity >= 0.0 && c.min_linearity <= 1.0, "min_linearity", "in [0, 1]");
    r.Optional("max_inclination_deg", &c.max_inclination_deg);
    r.Check(c.max_inclination_deg > 0.0 && c.max_inclination_deg <= 90.0, "max_inclination_deg",
            "in (0, 90]");
    positive("cluster_radius_m", &c.cluster_radius_m);
    positive("merge_lateral_m", &c.merge_lateral_m);
    positive("merge_height_m", &c.merge_height_m);
    r.Optional("merge_gap_m", &c.merge_gap_m);
    r.Check(c.merge_gap_m >= 0.0, "merge_gap_m", ">= 0");
    r.Optional("min_wire_points", &c.min_wire_points);
    r.Check(c.min_wire_points >= 12, "min_wire_points", ">= 12");
    positive("min_wire_length_m", &c.min_wire_length_m);
    config::Reader fit = r.Child("fit");
    c.fit = LoadWireFitConfig(fit);
    positive("tower_voxel_m", &c.tower_voxel_m);
    r.Finish();
    return c;
}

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
