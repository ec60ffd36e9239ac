// The extension module granpipe._granpipe: the engine of the CLI, bound with pybind11.
// Everything a user calls is re-exported (and documented) by the package granpipe/.
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"
#include "run/build_info.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_granpipe, m) {
    using namespace granpipe;
    m.doc() =
        "granpipe's engine from Python: scenarios, simulations, run directories and the "
        "statistics of `granpipe stats`, on the same libraries as the granpipe program "
        "(docs/python.md). Import the package granpipe rather than this module.";
    m.attr("__version__") = GRANPIPE_VERSION;
    m.def(
        "version_text", [] { return version_text(build_info()); },
        "What `granpipe --version` prints: the version, git commit, build type, compiler.");
    python::bind_errors(m);
    python::bind_scenario(m);
    python::bind_simulation(m);
    python::bind_run(m);
    python::bind_stats(m);
}
