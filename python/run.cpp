// granpipe.run's C++ half: an ordinary run directory made by execute_run, as
// `granpipe run SCENARIO --out DIR` makes it, with this process's command line in its
// summary.json. The run installs the CLI's stop handlers for its duration (Ctrl-C ends it
// resumably, as in the CLI) and puts Python's back afterwards, raising KeyboardInterrupt
// for a SIGINT it received.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "python/bindings.hpp"
#include "run/new_run_directory.hpp"
#include "run/provenance.hpp"
#include "run/run_driver.hpp"
#include "run/signals.hpp"
#include "scenario/config_validate.hpp"

namespace py = pybind11;

namespace granpipe::python {

namespace {

namespace fs = std::filesystem;

/// Python's handlers of SIGINT and SIGTERM, put back when it goes.
class SavedHandlers {
  public:
    SavedHandlers() {
        sigaction(SIGINT, nullptr, &int_);
        sigaction(SIGTERM, nullptr, &term_);
    }
    ~SavedHandlers() {
        sigaction(SIGINT, &int_, nullptr);
        sigaction(SIGTERM, &term_, nullptr);
    }
    SavedHandlers(const SavedHandlers&) = delete;
    SavedHandlers& operator=(const SavedHandlers&) = delete;

  private:
    struct sigaction int_ {};
    struct sigaction term_ {};
};

py::dict run(const Scenario& scenario, const std::string& out, std::optional<std::int64_t> steps,
             bool figures, bool analysis, bool progress,
             const std::vector<std::string>& command_line) {
    RunRequest request;
    request.config = scenario.config;
    if (steps) {
        request.config.scenario.steps = *steps;
        request.config.sources.keys["scenario.steps"] = fmt::format("steps={}", *steps);
        validate(request.config);
    }
    request.directory = out;
    request.quiet = !progress;
    request.figures = figures;
    request.analysis = analysis;
    for (const std::string& w : collect_warnings(request.config)) warn(w);
    std::vector<const char*> argv;
    for (const std::string& a : command_line) argv.push_back(a.c_str());
    record_command_line(static_cast<int>(argv.size()), argv.data());

    create_new_run_directory(request.directory, "out=" + out);
    RunOutcome outcome;
    int signal = 0;
    {
        SavedHandlers python_handlers;
        clear_stop_signal();
        py::gil_scoped_release release;
        try {
            outcome = execute_run(request);
        } catch (const InputError&) {
            fs::remove_all(request.directory);  // bad input: no half-made run directory
            throw;
        }
        signal = pending_stop_signal();
        clear_stop_signal();
    }
    if (signal == SIGINT) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    if (signal != 0) {
        std::raise(signal);  // to Python's handler (SIGTERM: the default ends the process)
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    py::dict d;
    d["directory"] = request.directory.string();
    d["complete"] = outcome.complete;
    d["first_step"] = outcome.first_step;
    d["last_step"] = outcome.last_step;
    d["wall_s"] = outcome.wall_s;
    d["analysis"] = outcome.post_run.analysis;
    d["figures"] = outcome.post_run.figures;
    return d;
}

}  // namespace

void bind_run(py::module_& m) {
    m.def("_run", &run, py::arg("scenario"), py::arg("out"), py::arg("steps"), py::arg("figures"),
          py::arg("analysis"), py::arg("progress"), py::arg("command_line"),
          "execute_run into the new directory `out` (granpipe.run wraps it): returns how it "
          "went, {directory, complete, first_step, last_step, wall_s, analysis, figures}.");
}

}  // namespace granpipe::python
