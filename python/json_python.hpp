// JSON values (the results files and estimators of analysis/ serialise to nlohmann::json)
// as Python objects and back: dicts, lists, int, float, bool, str, None. Numbers keep their
// bits (NaN and infinities included, which JSON text would lose).
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace granpipe::python {

pybind11::object to_python(const nlohmann::json& j);
nlohmann::json from_python(pybind11::handle o);

}  // namespace granpipe::python
