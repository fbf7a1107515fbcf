// The objects the Python module hands out: a world, a flight (simulated live or read back from
// a recording) and a prior map, each owning what it needs so that Python may keep any of them.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "spanbench/localizer/prior_map.hpp"
#include "spanbench/localizer/types.hpp"
#include "spanbench/loop/map.hpp"
#include "spanbench/sim/flight_record.hpp"
#include "spanbench/worlds/world.hpp"

namespace spanbench::python {

namespace py = pybind11;

struct World {
    virtual ~World() = default;
    worlds::World world;
    std::string dir;  ///< the folder it was loaded from or saved to ("" while only in memory)
};

struct Flight {
    std::shared_ptr<World> world;  ///< flown over (null for a recording read without its world)
    std::unique_ptr<sim::FrameSource> source;
    std::string dir;  ///< a recording's folder ("" for a live flight)
};

/// One frame of a flight and the IMU samples since the previous one (loop::ImuSince).
struct Frame {
    sim::RecordedFrame frame;
    std::vector<localizer::ImuSample> imu;
};

struct Map {
    loop::MapResult result;  ///< stats all zero for a map read from its folder
    bool built = false;      ///< built here (map_stats.json can be written)
};

/// The argument registrations of each part of the module (module.cpp calls them in order).
void BindWorld(py::module_& m);
void BindFlight(py::module_& m);
void BindMap(py::module_& m);
void BindLocalize(py::module_& m);
void BindExperiment(py::module_& m);

}  // namespace spanbench::python
