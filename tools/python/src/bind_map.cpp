// The prior map: built from a mapping flight (flown here over a world, or a recorded one) as
// `spanbench map` builds it, read from and saved to a map folder.
#include <pybind11/stl.h>

#include "convert.hpp"
#include "objects.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/localizer/config_yaml.hpp"
#include "spanbench/localizer/map_io.hpp"
#include "spanbench/sim/recorder.hpp"

namespace spanbench::python {
namespace {

std::shared_ptr<Map> Build(const std::shared_ptr<World>& world,
                           const std::shared_ptr<Flight>& flight, const std::string& mapping_flight,
                           const std::string& sensor, const std::string& imu,
                           const std::string& conditions, const std::string& config,
                           std::optional<std::string> content, const std::string& map_noise,
                           double map_noise_m, double map_noise_deg, std::uint64_t seed,
                           std::optional<int> frames) {
    Require((world != nullptr) != (flight != nullptr), "world",
            "give one of world (a mapping flight is flown) and flight (a recorded one)");
    Require(!frames || *frames >= 1, "frames", "must be >= 1");
    loop::MapOptions o;
    config::Reader r = config::Reader::FromFile(config);
    o.build = localizer::LoadMapBuildConfig(r);
    Require(!content || localizer::ParseMapContent(*content, &o.build.content), "content",
            "paper or full");
    Require(loop::ParseMapNoiseModel(map_noise, &o.noise.model), "map_noise", "survey or iid");
    Require(map_noise_m >= 0.0 && map_noise_m <= 10.0, "map_noise_m", "in [0, 10]");
    Require(map_noise_deg >= 0.0 && map_noise_deg <= 10.0, "map_noise_deg", "in [0, 10]");
    o.noise.frame_sigma_m = map_noise_m;
    o.noise.frame_sigma_deg = map_noise_deg;
    o.seed = seed;
    o.max_frames = frames.value_or(-1);
    auto out = std::make_shared<Map>();
    out->built = true;
    if (world) {
        sim::FlightSetup setup;
        setup.world_dir = world->dir;
        setup.flight = sim::LoadFlightConfigFile(mapping_flight);
        setup.lidar = sim::LoadLidarConfigFile(sensor);
        setup.imu = sim::LoadImuConfigFile(imu);
        setup.max_frames = o.max_frames;
        setup.conditions = sim::LoadConditionsFile(conditions).Mapping();
        try {
            sim::SimulatedFlight f(world->world, setup);
            out->result = loop::BuildMap(f, &f.world(), o);
        } catch (const std::invalid_argument& e) {
            Fail("mapping_flight", e.what());
        }
    } else {
        const worlds::World* truth = flight->world ? &flight->world->world : nullptr;
        out->result = loop::BuildMap(*flight->source, truth, o);
    }
    Require(!out->result.map.wires.empty(), frames ? "frames" : "mapping_flight",
            "the map holds no wire (" + std::to_string(out->result.stats.frames) +
                " frames aggregated): map more of the corridor");
    return out;
}

std::shared_ptr<Map> Load(const std::string& dir) {
    auto out = std::make_shared<Map>();
    out->result.map = localizer::LoadMap(dir);
    return out;
}

void Save(const Map& map, const std::string& out, bool force) {
    ClaimOut(out, force);
    io::StagedDir stage(out, "map.yaml");
    if (map.built) {
        loop::SaveMapResult(map.result, stage.path());
    } else {
        localizer::SaveMap(map.result.map, stage.path());
    }
    stage.Commit();
}

py::array_t<float> Points(const std::vector<Eigen::Vector3f>& points) {
    py::array_t<float> out({points.size(), std::size_t(3)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (int a = 0; a < 3; ++a) m(i, a) = points[i][a];
    }
    return out;
}

}  // namespace

void BindMap(py::module_& m) {
    py::class_<Map, std::shared_ptr<Map>>(m, "PriorMap",
                                          "The prior map: fitted wires, tower boxes, clouds.")
        .def_property_readonly("wire_count", [](const Map& p) { return p.result.map.wires.size(); })
        .def_property_readonly("tower_box_count",
                               [](const Map& p) { return p.result.map.tower_boxes.size(); })
        .def_property_readonly(
            "content", [](const Map& p) { return localizer::MapContentName(p.result.map.content); })
        .def_property_readonly(
            "towers", [](const Map& p) { return Points(p.result.map.towers); },
            "the non-wire cloud, N x 3 (world, m)")
        .def_property_readonly(
            "wire_points", [](const Map& p) { return Points(p.result.map.wire_points); },
            "the mapped wires' raw points (full maps only), N x 3")
        .def_property_readonly(
            "stats_json",
            [](const Map& p) {
                return p.built ? loop::MapStatsJson(p.result.stats) : std::string("null");
            },
            "map_stats.json of a map built here ('null' for one read from a folder)")
        .def("save", &Save, py::arg("out"), py::arg("force") = false,
             "map.yaml, towers.pcd (and wires.pcd, map_stats.json) into `out`");
    m.def("build_map", &Build, py::arg("world") = nullptr, py::arg("flight") = nullptr,
          py::arg("mapping_flight") = "configs/flights/mapping.yaml",
          py::arg("sensor") = "configs/sensors/vlp16.yaml",
          py::arg("imu") = "configs/imus/adis16448.yaml",
          py::arg("conditions") = "configs/conditions/default.yaml",
          py::arg("config") = "configs/localizer/map.yaml", py::arg("content") = py::none(),
          py::arg("map_noise") = "survey", py::arg("map_noise_m") = 0.02,
          py::arg("map_noise_deg") = 0.05, py::arg("seed") = 1, py::arg("frames") = py::none(),
          "The prior map (spanbench map): from a mapping flight flown over `world`, or from a "
          "recorded `flight`.");
    m.def("load_map", &Load, py::arg("dir"), "A map folder written by spanbench map.");
}

}  // namespace spanbench::python
