#include "analysis/json_record.hpp"

namespace granpipe {

JsonKeyError::JsonKeyError(std::string path, std::string problem)
    : std::runtime_error("key '" + path + "' " + problem),
      path_(std::move(path)),
      problem_(std::move(problem)) {}

JsonKeyError JsonKeyError::within(const std::string& key) const {
    return JsonKeyError("/" + key + path_, problem_);
}

namespace json_record {

namespace {

std::string what_it_is(const nlohmann::json& j) {
    if (j.is_null()) return "null";
    if (j.is_number_float()) return "a number with a fraction";
    if (j.is_number()) return "an integer";
    if (j.is_boolean()) return "a boolean";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    if (j.is_object()) return "an object";
    return j.type_name();
}

}  // namespace

void wrong_type(const nlohmann::json& j, const char* expected) {
    throw JsonKeyError("", "is " + what_it_is(j) + ", not " + expected);
}

}  // namespace json_record
}  // namespace granpipe
