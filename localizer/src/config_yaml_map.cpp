// The YAML loaders of the prior-map build config and its wire fit (config_yaml.hpp): over the
// defaults, ranges checked, unknown keys rejected.
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/map_builder.hpp"
#include "spanbench/localizer/wire_fit.hpp"

namespace spanbench::localizer {

WireFitConfig LoadWireFitConfig(config::Reader& r) {
    WireFitConfig c;
    r.Optional("error_threshold_m", &c.error_threshold_m);
    r.Check(c.error_threshold_m > 0.0, "error_threshold_m", "> 0");
    r.Optional("max_degree", &c.max_degree);
    r.Check(c.max_degree >= 1 && c.max_degree <= 9, "max_degree", "in [1, 9] (<= 120 bytes)");
    r.Optional("min_relative_gain", &c.min_relative_gain);
    r.Check(c.min_relative_gain >= 0.0 && c.min_relative_gain < 1.0, "min_relative_gain",
            "in [0, 1)");
    r.Finish();
    return c;
}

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
    positive("bundle_min_spacing_m", &c.bundle_min_spacing_m);
    r.Optional("bundle_min_peak", &c.bundle_min_peak);
    r.Check(c.bundle_min_peak > 0.0 && c.bundle_min_peak <= 1.0, "bundle_min_peak", "in (0, 1]");
    r.Optional("min_wire_points", &c.min_wire_points);
    r.Check(c.min_wire_points >= 12, "min_wire_points", ">= 12");
    positive("min_wire_length_m", &c.min_wire_length_m);
    config::Reader fit = r.Child("fit");
    c.fit = LoadWireFitConfig(fit);
    r.Optional("tower_reach_m", &c.tower_reach_m);
    r.Check(c.tower_reach_m >= 0.0, "tower_reach_m", ">= 0");
    r.Optional("min_span_fraction", &c.min_span_fraction);
    r.Check(c.min_span_fraction >= 0.0 && c.min_span_fraction <= 1.0, "min_span_fraction",
            "in [0, 1]");
    r.Optional("min_catenary_m", &c.min_catenary_m);
    r.Check(c.min_catenary_m >= 0.0, "min_catenary_m", ">= 0");
    r.Optional("max_catenary_m", &c.max_catenary_m);
    r.Check(c.max_catenary_m > c.min_catenary_m, "max_catenary_m", "> min_catenary_m");
    r.Optional("string_max_m", &c.string_max_m);
    r.Check(c.string_max_m >= 0.0, "string_max_m", ">= 0");
    positive("string_min_spread_m", &c.string_min_spread_m);
    positive("tower_voxel_m", &c.tower_voxel_m);
    std::string content = MapContentName(c.content);
    r.Optional("content", &content);
    r.Check(ParseMapContent(content, &c.content), "content", "paper or full");
    r.Optional("min_tower_point_height_m", &c.min_tower_point_height_m);
    r.Check(c.min_tower_point_height_m >= 0.0, "min_tower_point_height_m", ">= 0");
    r.Finish();
    return c;
}

MapErrorConfig LoadMapErrorConfig(config::Reader& r, const MapErrorConfig& defaults) {
    MapErrorConfig c = defaults;
    r.Optional("horizontal_sigma_m", &c.horizontal_sigma_m);
    r.Check(c.horizontal_sigma_m >= 0.0, "horizontal_sigma_m", ">= 0");
    r.Optional("vertical_sigma_m", &c.vertical_sigma_m);
    r.Check(c.vertical_sigma_m >= 0.0, "vertical_sigma_m", ">= 0");
    r.Finish();
    return c;
}

}  // namespace spanbench::localizer
