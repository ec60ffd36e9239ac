// The engine's exceptions as Python exceptions: the message is the one line the CLI
// prints after "granpipe: error: " (core/error.hpp), the class says which exit status the
// CLI would have given (InputError 2, EnvironmentError 3, BlowUpError 4).
#include <filesystem>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace granpipe::python {

namespace {

// Owned by the module (its attributes), which outlives every call that uses them.
PyObject* g_environment_error = nullptr;
PyObject* g_warning = nullptr;

}  // namespace

void warn(const std::string& message) {
    if (PyErr_WarnEx(g_warning, message.c_str(), 1) != 0) throw py::error_already_set();
}

void bind_errors(py::module_& m) {
    auto& input = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
    input.doc() =
        "Bad input the user can fix: a scenario key, a value out of range, a malformed or "
        "missing file, a corrupt checkpoint (the CLI's exit status 2). The message is the "
        "CLI's, naming the file, line, key and allowed range.";
    auto& environment =
        py::register_exception<EnvironmentError>(m, "EnvironmentError", PyExc_OSError);
    environment.doc() =
        "The machine refused: a file or directory that cannot be created, written or read, "
        "a missing tool (the CLI's exit status 3).";
    g_environment_error = environment.ptr();
    auto& blow_up = py::register_exception<BlowUpError>(m, "BlowUpError", PyExc_RuntimeError);
    blow_up.doc() =
        "The simulation left physics (docs/model.md, \"Blow-ups\"): the message names the "
        "step, the grain and the quantity (the CLI's exit status 4).";
    g_warning = PyErr_NewExceptionWithDoc(
        "granpipe.GranpipeWarning",
        "A physics warning (a contact resolved by too few steps, gamma * dt > 0.1) or a "
        "note on an initial-state file: the CLI prints these on stderr and runs on.",
        PyExc_UserWarning, nullptr);
    if (g_warning == nullptr) throw py::error_already_set();
    m.attr("GranpipeWarning") = py::reinterpret_steal<py::object>(g_warning);

    // What the CLI reports as the environment (exit 3) from wherever it comes.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const std::filesystem::filesystem_error& e) {
            PyErr_SetString(g_environment_error, e.what());
        } catch (const std::system_error& e) {
            PyErr_SetString(g_environment_error, e.what());
        }
    });
}

}  // namespace granpipe::python
