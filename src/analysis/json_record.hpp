// Result structs as JSON objects, both ways from one list of fields per struct
// (GRANPIPE_JSON_FIELDS). Writing stores each field under its own name; an empty
// std::optional leaves its key out; a non-finite number is written as null (JSON has
// none). Reading refuses a missing key or a value of the wrong type with a JsonKeyError
// that names the key's path from the document's root ("/distances/fit/power_law/alpha"),
// never falling back to a default: a renamed key is an error, not a silent zero. A null
// read into a floating-point field is NaN, the number that was written. Keys a struct
// does not list are ignored.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace granpipe {

/// A key of a result document that is missing or holds a value of the wrong type.
class JsonKeyError : public std::runtime_error {
  public:
    JsonKeyError(std::string path, std::string problem);
    /// JSON pointer of the key from the document's root, "/distances/n".
    const std::string& path() const { return path_; }
    /// "is missing", "is a string, not a number", ...
    const std::string& problem() const { return problem_; }
    /// The same error seen from one level up: `key` (or an array index) leads the path.
    JsonKeyError within(const std::string& key) const;

  private:
    std::string path_, problem_;
};

namespace json_record {

template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};
template <typename T>
struct IsStringMap : std::false_type {};
template <typename T>
struct IsStringMap<std::map<std::string, T>> : std::true_type {};

/// Throws JsonKeyError (empty path) saying what `j` is instead of `expected`.
[[noreturn]] void wrong_type(const nlohmann::json& j, const char* expected);

/// Reads `j` into `value`: numbers, bools, strings, vectors, string-keyed maps, any JSON
/// value (nlohmann::json), and types with a from_json of their own (a struct's reads its
/// keys with get, which refuses a `j` that is not an object).
template <typename T>
void read(const nlohmann::json& j, T& value) {
    if constexpr (std::is_same_v<T, nlohmann::json>) {
        value = j;
    } else if constexpr (std::is_same_v<T, bool>) {
        if (!j.is_boolean()) wrong_type(j, "a boolean");
        value = j.get<bool>();
    } else if constexpr (std::is_floating_point_v<T>) {
        if (j.is_null()) {
            value = std::numeric_limits<T>::quiet_NaN();  // written from a non-finite number
        } else {
            if (!j.is_number()) wrong_type(j, "a number");
            value = j.get<T>();
        }
    } else if constexpr (std::is_integral_v<T>) {
        if (!j.is_number_integer()) wrong_type(j, "an integer");
        if constexpr (std::is_unsigned_v<T>) {
            if (!j.is_number_unsigned()) wrong_type(j, "a non-negative integer");
        }
        value = j.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
        if (!j.is_string()) wrong_type(j, "a string");
        value = j.get<std::string>();
    } else if constexpr (IsVector<T>::value) {
        if (!j.is_array()) wrong_type(j, "an array");
        value.clear();
        value.resize(j.size());
        for (std::size_t i = 0; i < j.size(); ++i) {
            try {
                read(j[i], value[i]);
            } catch (const JsonKeyError& e) {
                throw e.within(std::to_string(i));
            }
        }
    } else if constexpr (IsStringMap<T>::value) {
        if (!j.is_object()) wrong_type(j, "an object");
        value.clear();
        for (const auto& [key, item] : j.items()) {
            try {
                read(item, value[key]);
            } catch (const JsonKeyError& e) {
                throw e.within(key);
            }
        }
    } else {
        from_json(j, value);  // a struct's keys (get: j must be an object) or its own form
    }
}

/// Reads the required key `key` of the object `j` into `value`.
template <typename T>
void get(const nlohmann::json& j, const char* key, T& value) {
    if (!j.is_object()) wrong_type(j, "an object");
    const auto it = j.find(key);
    if (it == j.end()) throw JsonKeyError("/" + std::string(key), "is missing");
    try {
        read(*it, value);
    } catch (const JsonKeyError& e) {
        throw e.within(key);
    }
}

/// An optional key: absent leaves `value` empty.
template <typename T>
void get(const nlohmann::json& j, const char* key, std::optional<T>& value) {
    if (!j.is_object()) wrong_type(j, "an object");
    value.reset();
    if (j.find(key) == j.end()) return;
    get(j, key, value.emplace());
}

template <typename T>
void put(nlohmann::json& j, const char* key, const T& value) {
    j[key] = value;
}

template <typename T>
void put(nlohmann::json& j, const char* key, const std::optional<T>& value) {
    if (value) j[key] = *value;
}

/// put and get as function objects, for a struct whose file also holds keys derived from
/// its fields (for the reader of the file, not read back): one function template lists the
/// fields, `fields(j, value, Put{})` in to_json (which then adds the derived keys) and
/// `fields(j, value, Get{})` in from_json.
struct Put {
    template <typename T>
    void operator()(nlohmann::json& j, const char* key, const T& value) const {
        put(j, key, value);
    }
};
struct Get {
    template <typename T>
    void operator()(const nlohmann::json& j, const char* key, T& value) const {
        get(j, key, value);
    }
};

}  // namespace json_record
}  // namespace granpipe

#define GRANPIPE_JSON_PUT(field) \
    ::granpipe::json_record::put(granpipe_json, #field, granpipe_value.field);
#define GRANPIPE_JSON_GET(field) \
    ::granpipe::json_record::get(granpipe_json, #field, granpipe_value.field);

/// Defines to_json and from_json of `Type` (declared beside the type) from the list of its
/// fields, each stored under its own name. For a .cpp file, in the type's namespace.
#define GRANPIPE_JSON_FIELDS(Type, ...)                                           \
    void to_json(nlohmann::json& granpipe_json, const Type& granpipe_value) {     \
        granpipe_json = nlohmann::json::object();                                 \
        NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(GRANPIPE_JSON_PUT, __VA_ARGS__)) \
    }                                                                             \
    void from_json(const nlohmann::json& granpipe_json, Type& granpipe_value) {   \
        NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(GRANPIPE_JSON_GET, __VA_ARGS__)) \
    }

/// The same for a `Type` that extends `Base` (a struct of the analysis library with the
/// fields of a report section added): Base's keys, then the listed fields, in one object.
#define GRANPIPE_JSON_FIELDS_EXTENDING(Type, Base, ...)                           \
    void to_json(nlohmann::json& granpipe_json, const Type& granpipe_value) {     \
        to_json(granpipe_json, static_cast<const Base&>(granpipe_value));         \
        NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(GRANPIPE_JSON_PUT, __VA_ARGS__)) \
    }                                                                             \
    void from_json(const nlohmann::json& granpipe_json, Type& granpipe_value) {   \
        from_json(granpipe_json, static_cast<Base&>(granpipe_value));             \
        NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(GRANPIPE_JSON_GET, __VA_ARGS__)) \
    }
