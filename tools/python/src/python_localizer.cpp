#include "python_localizer.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "convert.hpp"
#include "objects.hpp"

namespace spanbench::python {

localizer::FrameResult MakeResult(const py::handle& pose, const py::handle& covariance,
                                  const std::string& status, double score, int iterations,
                                  const std::string& key) {
    localizer::FrameResult out;
    out.T_map_lidar = ArrayPose(pose, key + ": pose");
    if (status == "ok") {
        out.status = localizer::Status::kOk;
    } else if (status == "degraded") {
        out.status = localizer::Status::kDegraded;
    } else if (status == "lost") {
        out.status = localizer::Status::kLost;
    } else {
        Fail(key + ": status", "ok, degraded or lost, got '" + status + "'");
    }
    out.score = score;
    out.iterations = iterations;
    if (covariance.is_none()) return out;
    using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
    Array c;
    try {
        c = py::cast<Array>(covariance);
    } catch (const py::cast_error&) {
        Fail(key + ": covariance", "expected a 6x6 or 3x3 matrix or None");
    }
    const int n = c.ndim() == 2 && c.shape(0) == c.shape(1) ? static_cast<int>(c.shape(0)) : 0;
    Require(n == 6 || n == 3, key + ": covariance", "expected a 6x6 or 3x3 matrix or None");
    const auto m = c.unchecked<2>();
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            Require(std::isfinite(m(i, j)) && m(i, j) == m(j, i), key + ": covariance",
                    "must be finite and symmetric");
            out.covariance(i, j) = m(i, j);
        }
    }
    out.has_covariance = true;
    return out;
}

localizer::FrameResult ResultOf(const py::handle& r, const std::string& who) {
    const std::string key = who + ".process";
    if (py::isinstance<localizer::FrameResult>(r)) return r.cast<localizer::FrameResult>();
    if (!py::isinstance<py::tuple>(r)) return MakeResult(r, py::none(), "ok", 0.0, 0, key);
    const py::tuple t = r.cast<py::tuple>();
    Require(t.size() >= 1 && t.size() <= 3, key,
            "return a FrameResult, a 4x4 pose or (pose, covariance[, status])");
    const py::object covariance = t.size() > 1 ? py::object(t[1]) : py::object(py::none());
    return MakeResult(t[0], covariance, t.size() > 2 ? py::str(t[2]).cast<std::string>() : "ok",
                      0.0, 0, key);
}

PythonLocalizer::PythonLocalizer(py::object instance, std::string name)
    : instance_(std::move(instance)), name_(std::move(name)) {}

PythonLocalizer::~PythonLocalizer() {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
}

localizer::FrameResult PythonLocalizer::process(
    const localizer::LidarFrame& frame, const std::vector<localizer::ImuSample>& since_last) {
    py::gil_scoped_acquire gil;
    const auto start = std::chrono::steady_clock::now();
    const py::object returned =
        instance_.attr("process")(LidarArray(frame), ImuArray(since_last), frame.t_start);
    localizer::FrameResult out = ResultOf(returned, name_);
    out.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

loop::LocalizerFactory PythonFactory(const py::object& cls, const std::string& name) {
    // Held by a shared pointer whose deleter takes the GIL: copies of the factory made by the
    // closed loop never touch Python's reference counts.
    const std::shared_ptr<py::object> held(new py::object(cls), [](py::object* p) {
        py::gil_scoped_acquire gil;
        delete p;
    });
    return [held, name](
               const localizer::PriorMap& map,
               const localizer::LocalizerInit& init) -> std::unique_ptr<localizer::Localizer> {
        py::gil_scoped_acquire gil;
        auto copy = std::make_shared<Map>();
        copy->result.map = map;
        py::object instance = (*held)(copy, init);
        Require(py::hasattr(instance, "process"), name, "the class has no process() method");
        return std::make_unique<PythonLocalizer>(std::move(instance), name);
    };
}

}  // namespace spanbench::python
