// granpipe.Scenario: a validated Config whose keys are attributes of its tables
// (s.grains.count), read and written through the one list of fields
// (scenario/config_fields.hpp). Every change is a `--set table.key=value` of the CLI
// (apply_override) followed by validate(), so it is refused with the CLI's message.
#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "python/bindings.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_fields.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"
#include "scenario/did_you_mean.hpp"

namespace py = pybind11;

namespace granpipe::python {

namespace {

py::object to_python(bool v) {
    return py::bool_(v);
}
py::object to_python(int v) {
    return py::int_(v);
}
py::object to_python(std::int64_t v) {
    return py::int_(v);
}
py::object to_python(std::uint64_t v) {
    return py::int_(v);
}
py::object to_python(double v) {
    return py::float_(v);
}
py::object to_python(const std::string& v) {
    return py::str(v);
}
template <typename Ref, std::size_t N>
py::object to_python(const EnumField<Ref, N>& f) {
    return py::str(std::string(enum_name(f.value, f.names)));
}
template <typename Ref, std::size_t N>
py::object to_python(const ChoiceField<Ref, N>& f) {
    return py::str(f.value);
}
template <typename Ref>
py::object to_python(const PathField<Ref>& f) {
    return py::str(f.value);
}

/// One key of the list, as Python shows it.
struct Key {
    std::string table, key, doc;
    std::string dotted() const { return table + "." + key; }
};

/// The keys of visit_fields, in file order.
const std::vector<Key>& all_keys() {
    static const std::vector<Key> keys = [] {
        std::vector<Key> k;
        const Config c;
        visit_fields(c, [&](const FieldInfo& info, const auto&) {
            k.push_back({std::string(info.table), std::string(info.key), std::string(info.doc)});
        });
        return k;
    }();
    return keys;
}

std::vector<std::string> table_keys(std::string_view table) {
    std::vector<std::string> keys;
    for (const Key& k : all_keys())
        if (k.table == table) keys.push_back(k.key);
    return keys;
}

const Key* find_key(std::string_view table, std::string_view key) {
    for (const Key& k : all_keys())
        if (k.table == table && k.key == key) return &k;
    return nullptr;
}

/// A Python value as the text of `--set key=<text>`: what a user would type for it.
std::string value_text(std::string_view dotted, py::handle v) {
    PyObject* o = v.ptr();
    if (PyBool_Check(o)) return o == Py_True ? "true" : "false";
    if (PyLong_Check(o) || (!PyFloat_Check(o) && PyIndex_Check(o)))
        return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(o)));
    if (PyFloat_Check(o)) return toml_float(v.cast<double>());
    if (PyUnicode_Check(o)) return toml_string(v.cast<std::string>());
    if (py::hasattr(v, "__fspath__"))
        return toml_string(py::module_::import("os").attr("fspath")(v).cast<std::string>());
    if (py::hasattr(v, "__float__")) {
        const double d = PyFloat_AsDouble(o);
        if (d == -1.0 && PyErr_Occurred()) throw py::error_already_set();
        return toml_float(d);
    }
    throw py::type_error(fmt::format("{}: a {} is not a scenario value (int, float, bool or str)",
                                     dotted, std::string(py::str(v.get_type().attr("__name__")))));
}

/// `assignments` (dotted key, value) applied in order as --set, then validated: the
/// scenario changes only if all of them pass.
void set_keys(Scenario& s, const std::vector<std::pair<std::string, py::object>>& assignments) {
    Config changed = s.config;
    for (const auto& [dotted, value] : assignments)
        apply_override(changed, fmt::format("{}={}", dotted, value_text(dotted, value)));
    validate(changed);
    s.config = std::move(changed);
}

void set_one(Scenario& s, const std::string& dotted, py::object value) {
    set_keys(s, {{dotted, std::move(value)}});
}

Scenario checked(Config config) {
    validate(config);
    return Scenario{std::move(config)};
}

/// One table of a scenario: its keys as attributes.
struct ScenarioTable {
    py::object owner;  // the Scenario, kept alive
    std::string table;
    Scenario& scenario() const { return owner.cast<Scenario&>(); }
};

py::object table_get(const ScenarioTable& t, const std::string& key) {
    if (find_key(t.table, key) == nullptr) {
        const auto hint = closest_match(key, table_keys(t.table));
        throw py::attribute_error(
            fmt::format("[{}] has no key '{}'{}", t.table, key,
                        hint ? fmt::format(" (did you mean '{}'?)", *hint) : std::string()));
    }
    return field_value(t.scenario().config, t.table + "." + key);
}

std::string table_repr(const ScenarioTable& t) {
    std::string text = fmt::format("[{}]", t.table);
    for (const Key& k : all_keys()) {
        if (k.table != t.table) continue;
        text +=
            fmt::format("\n{} = {}  # {}", k.key,
                        std::string(py::repr(field_value(t.scenario().config, k.dotted()))), k.doc);
    }
    return text;
}

std::string table_doc(std::string_view table) {
    std::string doc = fmt::format(
        "The [{}] table: each key an attribute (read: its value; assigned: set through the "
        "CLI's --set and validated, raising InputError with the CLI's message).\n",
        table);
    for (const Key& k : all_keys())
        if (k.table == table) doc += fmt::format("\n{}: {}", k.key, k.doc);
    return doc;
}

py::dict as_dict(const Scenario& s) {
    py::dict tables;
    for (std::string_view table : kConfigTables) {
        py::dict keys;
        for (const Key& k : all_keys())
            if (k.table == table) keys[py::str(k.key)] = field_value(s.config, k.dotted());
        tables[py::str(std::string(table))] = keys;
    }
    return tables;
}

}  // namespace

py::object field_value(const Config& config, std::string_view dotted) {
    py::object value;
    visit_fields(config, [&](const FieldInfo& info, const auto& field) {
        if (!value && dotted_key(info) == dotted) value = to_python(field);
    });
    if (!value)
        throw InputError(fmt::format("unknown key '{}' (granpipe.Scenario.keys() lists them)",
                                     std::string(dotted)));
    return value;
}

void bind_scenario(py::module_& m) {
    py::class_<ScenarioTable>(m, "ScenarioTable",
                              "One table of a Scenario ([grains], [pipe], ...): its keys as "
                              "attributes; dir() lists them, repr() shows them with their "
                              "units and meaning.")
        .def("__getattr__", &table_get)
        .def("__setattr__",
             [](const ScenarioTable& t, const std::string& key, py::object value) {
                 set_one(t.scenario(), t.table + "." + key, std::move(value));
             })
        .def("__dir__", [](const ScenarioTable& t) { return table_keys(t.table); })
        .def("__repr__", &table_repr);

    py::class_<Scenario> scenario(
        m, "Scenario",
        "A scenario: every parameter of a run (docs/config.md), always valid.\n\n"
        "Its tables are attributes and their keys attributes of those: s.grains.count, "
        "s.contact.mu. Assigning one (s.grains.count = 300) or calling set() goes through "
        "the CLI's --set and validation, so a bad key or value raises InputError with the "
        "message `granpipe run --set` prints, and leaves the scenario as it was. Made by "
        "granpipe.scenario(name) or granpipe.load_scenario(path).");
    scenario
        .def(py::init([](const std::string& name_or_path) {
                 return checked(resolve_scenario(name_or_path));
             }),
             py::arg("name_or_path") = "poschel1992",
             "A built-in scenario by name, else the TOML file at that path (as the CLI's "
             "scenario argument), validated.")
        .def(
            "get",
            [](const Scenario& s, const std::string& key) { return field_value(s.config, key); },
            py::arg("key"), "The value of a dotted key, e.g. get(\"contact.mu\").")
        .def("set", &set_one, py::arg("key"), py::arg("value"),
             "Sets one dotted key as `--set key=value` does, then validates the scenario: "
             "InputError (the CLI's message) leaves it unchanged.")
        .def(
            "set",
            [](Scenario& s, const py::dict& values) {
                std::vector<std::pair<std::string, py::object>> assignments;
                for (const auto& [key, value] : values)
                    assignments.emplace_back(py::str(key),
                                             py::reinterpret_borrow<py::object>(value));
                set_keys(s, assignments);
            },
            py::arg("values"),
            "Sets several dotted keys ({\"grains.count\": 300, \"pipe.length_m\": 3.0}) as "
            "one command line of --set does: all applied, then validated once, so keys that "
            "must change together can.")
        .def_static(
            "keys",
            [] {
                std::vector<std::string> k;
                for (const Key& key : all_keys()) k.push_back(key.dotted());
                return k;
            },
            "Every dotted key, in the order of a scenario file.")
        .def_static(
            "describe",
            [](const std::string& dotted) {
                for (const Key& k : all_keys())
                    if (k.dotted() == dotted) return k.doc;
                throw InputError(fmt::format("unknown key '{}'", dotted));
            },
            py::arg("key"), "The unit and meaning of a dotted key, one line.")
        .def(
            "to_toml", [](const Scenario& s) { return to_toml(s.config); },
            "The complete scenario as TOML, every key with a comment (what `granpipe config` "
            "prints); load_scenario() of it gives the same scenario.")
        .def(
            "save",
            [](const Scenario& s, const std::filesystem::path& path) {
                write_file_atomically(path, to_toml(s.config));
            },
            py::arg("path"), "Writes to_toml() to `path` (atomically).")
        .def("to_dict", &as_dict, "{table: {key: value}}, every key.")
        .def(
            "warnings", [](const Scenario& s) { return collect_warnings(s.config); },
            "The physics warnings the CLI prints for this scenario (dt against the contact "
            "time, gamma * dt).")
        .def(
            "copy", [](const Scenario& s) { return s; }, "An independent copy.")
        .def("__copy__", [](const Scenario& s) { return s; })
        .def("__deepcopy__", [](const Scenario& s, py::dict) { return s; })
        .def("__eq__", [](const Scenario& a,
                          const Scenario& b) { return to_toml(a.config) == to_toml(b.config); })
        .def("__repr__",
             [](const Scenario& s) {
                 return fmt::format("<granpipe.Scenario '{}': {} grains, L = {} m, seed {}>",
                                    s.config.scenario.name, s.config.grains.count,
                                    s.config.pipe.length_m, s.config.scenario.seed);
             })
        .def(py::pickle([](const Scenario& s) { return to_toml(s.config); },
                        [](const std::string& toml) {
                            return checked(load_config_string(toml, "pickled scenario"));
                        }));
    for (std::string_view table : kConfigTables) {
        scenario.def_property_readonly(
            std::string(table).c_str(),
            [table = std::string(table)](py::object self) {
                return ScenarioTable{self, table};
            },
            table_doc(table).c_str());
    }

    m.def(
        "scenario", [](const std::string& name) { return checked(resolve_scenario(name)); },
        py::arg("name"),
        "A built-in scenario (granpipe.scenarios() lists them), or a TOML file, as the "
        "CLI's scenario argument; validated.");
    m.def(
        "load_scenario",
        [](const std::filesystem::path& path) { return checked(load_config_file(path)); },
        py::arg("path"),
        "A scenario file (TOML: every key optional, from the paper's values), validated; "
        "InputError names the file, line and key.");
    m.def(
        "scenarios",
        [] {
            py::dict out;
            for (const BuiltinScenario& b : builtin_scenarios())
                out[py::str(b.name)] = b.description;
            return out;
        },
        "The built-in scenarios: {name: description}, as `granpipe scenarios` lists them.");
}

}  // namespace granpipe::python
