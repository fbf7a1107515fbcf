// A localizer written in Python, run wherever a built-in one runs: the closed loop calls
// `instance.process(scan, imu, t_start)` frame by frame through this adapter.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "spanbench/localizer/localizer.hpp"
#include "spanbench/loop/localize.hpp"

namespace spanbench::python {

namespace py = pybind11;

/// A result from its parts: a 4x4 pose, a covariance (6x6, translation first, or 3x3 for the
/// position alone; None: the method states none) and a status (ok, degraded, lost).
localizer::FrameResult MakeResult(const py::handle& pose, const py::handle& covariance,
                                  const std::string& status, double score, int iterations,
                                  const std::string& key);

/// What a Python `process` may return, as a FrameResult: a spanbench.FrameResult, a 4x4 pose,
/// or a tuple (pose, covariance 6x6 or None[, status]). `who` names the method in errors.
localizer::FrameResult ResultOf(const py::handle& returned, const std::string& who);

class PythonLocalizer : public localizer::Localizer {
  public:
    PythonLocalizer(py::object instance, std::string name);
    ~PythonLocalizer() override;
    /// Calls the instance with the scan (a structured array: x y z intensity ring time), the
    /// IMU samples (N x 7) and the frame's start time; its wall time is measured here.
    localizer::FrameResult process(const localizer::LidarFrame& frame,
                                   const std::vector<localizer::ImuSample>& since_last) override;
    std::string name() const override { return name_; }

  private:
    py::object instance_;
    std::string name_;
};

/// A factory making `cls(prior_map, init)` (a copy of the map, the known start) per run.
loop::LocalizerFactory PythonFactory(const py::object& cls, const std::string& name);

}  // namespace spanbench::python
