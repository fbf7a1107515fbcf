// Flights: simulated frame by frame over a world (as the closed loop streams them), recorded
// into a flight folder (spanbench fly), or read back from one.
#include <pybind11/stl.h>

#include <filesystem>
#include <stdexcept>

#include "convert.hpp"
#include "objects.hpp"
#include "spanbench/loop/frames.hpp"
#include "spanbench/sim/recorder.hpp"
#include "spanbench/sim/recording.hpp"
#include "spanbench/worlds/world_io.hpp"

namespace spanbench::python {
namespace {

std::shared_ptr<Flight> Load(const std::string& dir) {
    auto f = std::make_shared<Flight>();
    auto reader = std::make_unique<sim::FlightReader>(dir);
    if (std::filesystem::exists(reader->world_dir() + "/world.yaml")) {
        f->world = std::make_shared<World>();
        f->world->world = worlds::LoadWorld(reader->world_dir());
        f->world->dir = reader->world_dir();
    }
    f->source = std::move(reader);
    f->dir = dir;
    return f;
}

std::shared_ptr<Flight> Fly(const std::shared_ptr<World>& world, const std::string& flight,
                            const std::string& sensor, const std::string& imu,
                            const std::string& conditions, std::optional<std::string> faults,
                            std::optional<int> frames, std::optional<std::uint64_t> seed,
                            std::optional<std::string> out, bool force) {
    Require(world != nullptr, "world", "a spanbench.World");
    Require(!frames || *frames >= 1, "frames", "must be >= 1");
    sim::FlightSetup setup;
    setup.world_dir = world->dir;
    setup.flight = sim::LoadFlightConfigFile(flight);
    setup.lidar = sim::LoadLidarConfigFile(sensor);
    setup.imu = sim::LoadImuConfigFile(imu);
    if (faults) setup.flight.faults = sim::LoadFaultConfigFile(*faults);
    setup.conditions = sim::LoadConditionsFile(conditions).Inspection();
    if (seed) setup.flight.seed = *seed;
    setup.max_frames = frames.value_or(-1);
    const std::string source = faults ? "faults" : "flight";
    try {
        if (out) {
            Require(!world->dir.empty(), "world",
                    "save the world first (World.save): a recording names its world folder");
            ClaimOut(*out, force);
            sim::RecordOptions o;
            o.out_dir = *out;
            o.setup = setup;
            sim::RecordFlight(world->world, o);
            return Load(*out);
        }
        auto f = std::make_shared<Flight>();
        f->world = world;
        f->source = std::make_unique<sim::SimulatedFlight>(world->world, setup);
        return f;
    } catch (const std::invalid_argument& e) {  // the flight or faults do not fit this world
        Fail(source, e.what());
    }
}

Frame Next(Flight& f) {
    if (f.source->next_index() >= f.source->frame_count()) throw py::stop_iteration();
    Frame out;
    out.frame = f.source->Next();
    out.imu = loop::ImuSince(f.source->record(), out.frame.index);
    return out;
}

Frame At(Flight& f, int index) {
    auto* reader = dynamic_cast<sim::FlightReader*>(f.source.get());
    Require(reader != nullptr, "index", "frames by index are read from a recording only");
    Require(index >= 0 && index < reader->frame_count(), "index",
            "out of range: the flight has " + std::to_string(reader->frame_count()) + " frames");
    Frame out;
    out.frame = reader->Frame(index);
    out.imu = loop::ImuSince(reader->record(), index);
    return out;
}

}  // namespace

void BindFlight(py::module_& m) {
    py::class_<localizer::LocalizerInit>(m, "Init",
                                         "The known start every method is given (Sec. V).")
        .def(py::init<>())
        .def_property(
            "T_map_lidar0",
            [](const localizer::LocalizerInit& i) { return PoseArray(i.T_map_lidar0); },
            [](localizer::LocalizerInit& i, const py::object& a) {
                i.T_map_lidar0 = ArrayPose(a, "T_map_lidar0");
            })
        .def_readwrite("t0", &localizer::LocalizerInit::t0)
        .def_property(
            "v_map0",
            [](const localizer::LocalizerInit& i) {
                return py::array_t<double>(3, i.v_map0.data());
            },
            [](localizer::LocalizerInit& i, const py::array_t<double, py::array::forcecast>& v) {
                Require(v.size() == 3, "v_map0", "expected 3 numbers");
                i.v_map0 = Eigen::Vector3d(v.data()[0], v.data()[1], v.data()[2]);
            })
        .def_property(
            "T_imu_lidar",
            [](const localizer::LocalizerInit& i) { return PoseArray(i.T_imu_lidar); },
            [](localizer::LocalizerInit& i, const py::object& a) {
                i.T_imu_lidar = ArrayPose(a, "T_imu_lidar");
            });

    py::class_<Frame>(m, "Frame", "One scan (sensor frame, motion-distorted) and its IMU samples.")
        .def_property_readonly("index", [](const Frame& f) { return f.frame.index; })
        .def_property_readonly("t_start", [](const Frame& f) { return f.frame.t_start; })
        .def_property_readonly(
            "points", [](const Frame& f) { return ScanArray(f.frame.points); },
            "structured array: x y z intensity ring time label (time after t_start, s)")
        .def_property_readonly(
            "imu", [](const Frame& f) { return ImuArray(f.imu); },
            "IMU samples since the previous frame, N x 7: t gx gy gz ax ay az")
        .def("__len__", [](const Frame& f) { return f.frame.points.size(); })
        .def("__repr__", [](const Frame& f) {
            return "<spanbench.Frame " + std::to_string(f.frame.index) + ", " +
                   std::to_string(f.frame.points.size()) + " points>";
        });

    py::class_<Flight, std::shared_ptr<Flight>>(m, "Flight",
                                                "Frames of one flight in order, with its truth.")
        .def_property_readonly("frame_count",
                               [](const Flight& f) { return f.source->frame_count(); })
        .def("__len__", [](const Flight& f) { return f.source->frame_count(); })
        .def_property_readonly("next_index", [](const Flight& f) { return f.source->next_index(); })
        .def("__iter__", [](const std::shared_ptr<Flight>& f) { return f; })
        .def("__next__", &Next)
        .def("next", &Next, "the next frame (StopIteration after the last)")
        .def("frame", &At, py::arg("index"), "frame `index` of a recording")
        .def_property_readonly("dir", [](const Flight& f) { return f.dir; })
        .def_property_readonly("world", [](const Flight& f) { return f.world; })
        .def_property_readonly(
            "groundtruth",
            [](const Flight& f) { return TrajectoryArray(f.source->record().groundtruth); },
            "T_world_lidar at each scan start, N x 8 TUM rows")
        .def_property_readonly(
            "trajectory",
            [](const Flight& f) { return TrajectoryArray(f.source->record().trajectory); },
            "the dense ground truth at the IMU times, N x 8 TUM rows")
        .def_property_readonly(
            "imu", [](const Flight& f) { return ImuRecordArray(f.source->record().imu); },
            "every IMU sample, N x 7: t gx gy gz ax ay az")
        .def_property_readonly("scan_period_s",
                               [](const Flight& f) { return f.source->record().scan_period_s; })
        .def_property_readonly(
            "init", [](const Flight& f) { return loop::LocalizerInitOf(f.source->record()); },
            "the known start: first true pose, its velocity, the IMU extrinsic");

    m.def("fly", &Fly, py::arg("world"), py::arg("flight") = "configs/flights/inspect.yaml",
          py::arg("sensor") = "configs/sensors/vlp16.yaml",
          py::arg("imu") = "configs/imus/adis16448.yaml",
          py::arg("conditions") = "configs/conditions/default.yaml", py::arg("faults") = py::none(),
          py::arg("frames") = py::none(), py::arg("seed") = py::none(), py::arg("out") = py::none(),
          py::arg("force") = false,
          "A flight over `world` (spanbench fly): simulated as its frames are asked for, or, "
          "with `out`, recorded into that folder and read back.");
    m.def("load_flight", &Load, py::arg("dir"), "A recorded flight folder (meta.yaml complete).");
}

}  // namespace spanbench::python
