// Localizing: any built-in method frame by frame, several methods over a flight at once (as
// `spanbench localize` runs them), Python localizers beside them, and scoring against the truth.
#include <pybind11/stl.h>

#include <filesystem>

#include "convert.hpp"
#include "objects.hpp"
#include "python_localizer.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_path.hpp"
#include "spanbench/loop/experiment.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/sim/scoring.hpp"

namespace spanbench::python {
namespace {

// A built-in method fed frame by frame from Python; it holds the map it localizes in.
struct BuiltinLocalizer {
    std::shared_ptr<Map> map;
    std::unique_ptr<localizer::Localizer> localizer;
};

std::string ConfigFile(const std::string& method, const std::optional<std::string>& config) {
    const std::string file = config.value_or("configs/localizer/" + method + ".yaml");
    Require(std::filesystem::is_regular_file(config::DataPath(file)), config ? "config" : "method",
            "no such method config for '" + method + "' (" + file + ")");
    return config::DataPath(file);
}

std::shared_ptr<BuiltinLocalizer> MakeBuiltin(const std::string& method,
                                              const std::shared_ptr<Map>& map,
                                              const localizer::LocalizerInit& init,
                                              const std::optional<std::string>& config) {
    Require(map != nullptr, "prior_map", "a spanbench.PriorMap");
    auto out = std::make_shared<BuiltinLocalizer>();
    out->map = map;
    out->localizer =
        localizer::MakeLocalizerFromFile(method, ConfigFile(method, config), map->result.map, init);
    return out;
}

localizer::FrameResult Process(BuiltinLocalizer& l, const py::object& scan, const py::object& imu,
                               std::optional<double> t_start) {
    if (py::isinstance<Frame>(scan)) {
        const Frame& f = scan.cast<const Frame&>();
        const auto samples = imu.is_none() ? f.imu : ArrayImu(imu, "imu");
        return l.localizer->process(loop::ToLidarFrame(f.frame), samples);
    }
    Require(t_start.has_value(), "t_start", "required with a scan array (the scan's start time)");
    return l.localizer->process(ArrayLidarFrame(scan, *t_start, "scan"), ArrayImu(imu, "imu"));
}

// `methods`: built-in names, (name, config file) pairs and Python classes (named as the class).
std::vector<loop::MethodSpec> Specs(const py::list& methods) {
    std::vector<loop::MethodSpec> specs;
    Require(!methods.empty(), "methods", "a non-empty list");
    for (const py::handle& item : methods) {
        loop::MethodSpec spec;
        if (py::isinstance<py::str>(item)) {
            spec.name = item.cast<std::string>();
            spec.config_file = "configs/localizer/" + spec.name + ".yaml";
        } else if (py::isinstance<py::tuple>(item) && py::len(item) == 2) {
            spec.name = py::str(item[py::int_(0)]).cast<std::string>();
            spec.config_file = py::str(item[py::int_(1)]).cast<std::string>();
        } else if (py::isinstance<py::type>(item)) {
            spec.name = py::str(item.attr("__name__")).cast<std::string>();
            spec.factory = PythonFactory(py::reinterpret_borrow<py::object>(item), spec.name);
        } else {
            Fail("methods", "method names, (name, config file) pairs or Localizer classes");
        }
        Require(config::Reader::IsId(spec.name), "methods",
                "names of 1 to 64 letters, digits, '_' or '-' ('" + spec.name + "')");
        for (const loop::MethodSpec& s : specs) {
            Require(s.name != spec.name, "methods", "distinct names (" + spec.name + " twice)");
        }
        specs.push_back(std::move(spec));
    }
    return specs;
}

std::vector<loop::MethodRun> Localize(Flight& flight, const py::list& methods,
                                      const std::shared_ptr<Map>& map, std::optional<int> frames) {
    Require(map != nullptr, "prior_map", "a spanbench.PriorMap");
    Require(!frames || *frames >= 1, "frames", "must be >= 1");
    Require(flight.source->frame_count() >= 1, "flight", "the flight has no frames");
    return loop::Localize(*flight.source, Specs(methods), map->result.map, frames.value_or(-1));
}

std::string ScoreJson(const std::shared_ptr<World>& world, const py::object& groundtruth,
                      const py::object& estimate, double cruise_speed_mps) {
    Require(world != nullptr, "world", "a spanbench.World");
    std::vector<io::StampedPose> gt;
    if (py::isinstance<Flight>(groundtruth)) {
        gt = groundtruth.cast<const Flight&>().source->record().groundtruth;
    } else {
        gt = ArrayTrajectory(groundtruth, "groundtruth");
    }
    std::vector<io::StampedPose> est;
    if (py::isinstance<loop::MethodRun>(estimate)) {
        est = loop::StoredEstimate(estimate.cast<const loop::MethodRun&>());
    } else {
        est = ArrayTrajectory(estimate, "estimate");
    }
    Require(cruise_speed_mps >= 0.0, "cruise_speed_mps", "must be >= 0");
    sim::ScoreOptions options;
    options.cruise_speed_mps = cruise_speed_mps;
    return loop::ScoreJson(sim::ScoreTrajectory(gt, est, &world->world, options));
}

py::object Covariance(const localizer::FrameResult& r) {
    if (!r.has_covariance) return py::none();
    py::array_t<double> out({6, 6});
    auto m = out.mutable_unchecked<2>();
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) m(i, j) = r.covariance(i, j);
    }
    return std::move(out);
}

}  // namespace

void BindLocalize(py::module_& m) {
    py::class_<localizer::FrameResult>(m, "FrameResult", "One frame's estimate.")
        .def(py::init([](const py::object& pose, const py::object& covariance,
                         const std::string& status, double score, int iterations) {
                 return MakeResult(pose, covariance, status, score, iterations, "FrameResult");
             }),
             py::arg("pose"), py::arg("covariance") = py::none(), py::arg("status") = "ok",
             py::arg("score") = 0.0, py::arg("iterations") = 0)
        .def_property_readonly(
            "pose", [](const localizer::FrameResult& r) { return PoseArray(r.T_map_lidar); },
            "T_map_lidar at the frame's start, 4x4")
        .def_property_readonly("covariance", &Covariance,
                               "6x6, translation [m] then rotation [rad]; None without")
        .def_property_readonly(
            "status",
            [](const localizer::FrameResult& r) { return localizer::StatusName(r.status); })
        .def_readonly("score", &localizer::FrameResult::score)
        .def_readonly("iterations", &localizer::FrameResult::iterations)
        .def_readonly("wall_ms", &localizer::FrameResult::wall_ms)
        .def("__iter__", [](const localizer::FrameResult& r) {
            return py::iter(py::make_tuple(PoseArray(r.T_map_lidar), Covariance(r),
                                           localizer::StatusName(r.status)));
        });

    py::class_<BuiltinLocalizer, std::shared_ptr<BuiltinLocalizer>>(
        m, "BuiltinLocalizer", "A built-in method, fed frame by frame.")
        .def_property_readonly("name",
                               [](const BuiltinLocalizer& l) { return l.localizer->name(); })
        .def("process", &Process, py::arg("scan"), py::arg("imu") = py::none(),
             py::arg("t_start") = py::none(),
             "scan: a spanbench.Frame, or a structured array (x y z [intensity ring time]) with "
             "t_start; imu: N x 7 samples since the last call (a Frame's own by default)");
    m.def("make_localizer", &MakeBuiltin, py::arg("method"), py::arg("prior_map"), py::arg("init"),
          py::arg("config") = py::none(),
          "Built-in method `method` (configs/localizer/METHOD.yaml unless `config` is given).");

    py::class_<loop::MethodRun>(m, "MethodRun", "One method's run over a flight.")
        .def_readonly("name", &loop::MethodRun::name)
        .def_property_readonly(
            "estimate", [](const loop::MethodRun& r) { return TrajectoryArray(r.estimate); },
            "T_map_lidar at each scan start, N x 8 TUM rows (as estimate_NAME.tum holds them)")
        .def_property_readonly("status",
                               [](const loop::MethodRun& r) {
                                   std::vector<std::string> s;
                                   for (const loop::FrameLog& f : r.log)
                                       s.push_back(localizer::StatusName(f.status));
                                   return s;
                               })
        .def_property_readonly("wall_ms",
                               [](const loop::MethodRun& r) {
                                   std::vector<double> s;
                                   for (const loop::FrameLog& f : r.log) s.push_back(f.wall_ms);
                                   return s;
                               })
        .def_readonly("lost_frames", &loop::MethodRun::lost_frames)
        .def_readonly("degraded_frames", &loop::MethodRun::degraded_frames)
        .def(
            "write_tum",
            [](const loop::MethodRun& r, const std::string& path) {
                io::WriteTum(path, r.estimate);
            },
            py::arg("path"), "the estimate as a TUM file (estimate_NAME.tum)")
        .def_property_readonly("timing_csv",
                               [](const loop::MethodRun& r) { return loop::TimingCsv({r}); });

    m.def("localize", &Localize, py::arg("flight"), py::arg("methods"), py::arg("prior_map"),
          py::arg("frames") = py::none(),
          "Every method over the flight's next `frames` frames, frame by frame "
          "(spanbench localize); methods: names, (name, config) pairs or Localizer classes.");
    m.def("_score_json", &ScoreJson, py::arg("world"), py::arg("groundtruth"), py::arg("estimate"),
          py::arg("cruise_speed_mps") = 0.0);
}

}  // namespace spanbench::python
