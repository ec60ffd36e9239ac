// The C++ side of the Python module granpipe (docs/python.md): one bind_* function per
// concept, each adding its classes and functions to the extension module _granpipe, and
// the Scenario object they share. The pure-Python package granpipe/ wraps the module.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

#include "scenario/config.hpp"

namespace granpipe::python {

/// A scenario as Python holds it: a Config that passed validate() (every change goes
/// through the CLI's --set path and validation before it is kept).
struct Scenario {
    Config config;
};

/// granpipe.InputError (ValueError), EnvironmentError (OSError), BlowUpError
/// (RuntimeError), GranpipeWarning (UserWarning), and the translation of the engine's
/// exceptions into them.
void bind_errors(pybind11::module_& m);
/// Issues `message` as a granpipe.GranpipeWarning (raises if warnings are errors).
void warn(const std::string& message);

/// Scenario, its tables as attributes, scenario(), load_scenario(), scenarios().
void bind_scenario(pybind11::module_& m);
/// Simulation: advance, the particle arrays, energies, density, checkpoints.
void bind_simulation(pybind11::module_& m);
/// _run: a run directory made by execute_run, as `granpipe run` makes it.
void bind_run(pybind11::module_& m);
/// The estimators of analysis/ behind `granpipe stats` (the submodule _stats).
void bind_stats(pybind11::module_& m);

/// The dotted key's value in `config` as a Python object (int, float, bool or str);
/// throws InputError for an unknown key.
pybind11::object field_value(const Config& config, std::string_view dotted);

}  // namespace granpipe::python
