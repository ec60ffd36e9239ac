#include "python/json_python.hpp"

#include <string>

namespace py = pybind11;

namespace granpipe::python {

py::object to_python(const nlohmann::json& j) {
    switch (j.type()) {
        case nlohmann::json::value_t::null:
        case nlohmann::json::value_t::discarded:
            return py::none();
        case nlohmann::json::value_t::boolean:
            return py::bool_(j.get<bool>());
        case nlohmann::json::value_t::number_integer:
            return py::int_(j.get<std::int64_t>());
        case nlohmann::json::value_t::number_unsigned:
            return py::int_(j.get<std::uint64_t>());
        case nlohmann::json::value_t::number_float:
            return py::float_(j.get<double>());
        case nlohmann::json::value_t::string:
            return py::str(j.get<std::string>());
        case nlohmann::json::value_t::array: {
            py::list l;
            for (const auto& e : j) l.append(to_python(e));
            return l;
        }
        case nlohmann::json::value_t::object: {
            py::dict d;
            for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
            return d;
        }
        case nlohmann::json::value_t::binary:
            break;
    }
    throw py::type_error("a JSON value with no Python form (binary)");
}

nlohmann::json from_python(py::handle o) {
    if (o.is_none()) return nullptr;
    if (PyBool_Check(o.ptr())) return o.cast<bool>();
    if (PyLong_Check(o.ptr())) {  // as to_json writes them: counts unsigned
        const auto v = o.cast<py::int_>();
        if (v >= py::int_(0)) return v.cast<std::uint64_t>();
        return v.cast<std::int64_t>();
    }
    if (PyFloat_Check(o.ptr())) return o.cast<double>();
    if (PyUnicode_Check(o.ptr())) return o.cast<std::string>();
    if (py::isinstance<py::dict>(o)) {
        nlohmann::json j = nlohmann::json::object();
        for (const auto& [k, v] : o.cast<py::dict>())
            j[py::str(k).cast<std::string>()] = from_python(v);
        return j;
    }
    if (py::hasattr(o, "tolist")) return from_python(o.attr("tolist")());  // numpy
    if (py::isinstance<py::sequence>(o)) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& e : o) j.push_back(from_python(e));
        return j;
    }
    if (py::hasattr(o, "__float__")) {
        const double d = PyFloat_AsDouble(o.ptr());
        if (d == -1.0 && PyErr_Occurred()) throw py::error_already_set();
        return d;
    }
    throw py::type_error("not a JSON value: " + std::string(py::str(o.get_type())));
}

}  // namespace granpipe::python
