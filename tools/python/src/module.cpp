// The Python module `spanbench` (its compiled part, spanbench._spanbench): worlds, flights,
// prior maps, localizers, scores and experiments through the closed loop's own calls. Bad
// input raises ValueError with the one-line message the CLI prints (file:line: key: what).
#include <dlfcn.h>
#include <pybind11/pybind11.h>
#include <tbb/global_control.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "convert.hpp"
#include "objects.hpp"
#include "spanbench/common/atomic_file.hpp"
#include "spanbench/common/config_reader.hpp"
#include "spanbench/common/data_error.hpp"
#include "spanbench/common/data_path.hpp"
#include "spanbench/loop/errors.hpp"
#include "spanbench/plot/gnuplot.hpp"
#include "spanbench/worlds/generator.hpp"

namespace spanbench::python {
namespace {

// Shipped data found from any folder, as the CLI finds it: SPANBENCH_DATA, the share folder
// of an installed module (P/lib/pythonX.Y/dist-packages/spanbench -> P/share/spanbench), or the
// source tree for a module in its build tree.
void SetDataRoots() {
    namespace fs = std::filesystem;
    auto& roots = config::DataRoots();
    if (const char* env = std::getenv("SPANBENCH_DATA"); env != nullptr && *env != '\0') {
        roots.push_back(env);
    }
    Dl_info info;
    if (!dladdr(reinterpret_cast<void*>(&SetDataRoots), &info) || !info.dli_fname) return;
    std::error_code ec;
    const fs::path so = fs::weakly_canonical(info.dli_fname, ec);
    if (ec) return;
    const fs::path share =
        so.parent_path().parent_path().parent_path().parent_path().parent_path() / "share" /
        "spanbench";
    if (fs::is_directory(share / "configs", ec)) roots.push_back(share.string());
    const std::string build_tree = fs::weakly_canonical(SPANBENCH_BINARY_DIR, ec).string();
    if (!ec && so.string().rfind(build_tree + "/", 0) == 0) roots.push_back(SPANBENCH_SOURCE_DIR);
}

std::unique_ptr<tbb::global_control> threads;

void SetThreads(int n) {
    Require(n >= 0, "threads", "must be >= 0 (0: all cores)");
    threads.reset();
    if (n > 0) {
        threads = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(n));
    }
}

}  // namespace
}  // namespace spanbench::python

PYBIND11_MODULE(_spanbench, m) {
    using namespace spanbench;
    namespace sp = spanbench::python;
    m.doc() = "spanbench: the closed loop of LiDAR localization along power lines (docs/python.md)";
    sp::RegisterDtypes();
    sp::SetDataRoots();
    // The CLI's exit 2 (bad input) is ValueError here, its exit 3 (output, I/O) OSError.
    pybind11::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const config::ConfigError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const io::DataError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const loop::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const plot::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const worlds::GenerationError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const io::WriteError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const std::filesystem::filesystem_error& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    sp::BindWorld(m);
    sp::BindFlight(m);
    sp::BindMap(m);
    sp::BindLocalize(m);
    sp::BindExperiment(m);
    m.def("set_threads", &sp::SetThreads, pybind11::arg("n"),
          "TBB threads for the simulation and the methods (0: all cores); outputs do not depend "
          "on it");
    m.attr("__version__") = SPANBENCH_VERSION;
}
