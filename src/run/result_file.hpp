// Results files (analysis.json, summary.json, ensemble.json, twin.json, compare.json)
// written from their structs and read back into them. Reading is strict: a file that is
// not JSON, or that lacks a key of its struct or holds a value of the wrong type, is an
// InputError (exit 2) naming the file and the key, never a struct filled with defaults.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/json_record.hpp"

namespace granpipe {

/// The JSON document in `file`; InputError when it is missing or not JSON.
nlohmann::json parse_result_file(const std::filesystem::path& file);

/// InputError "FILE: key '/a/b' is missing" (or the key's other problem).
[[noreturn]] void throw_key_error(const std::filesystem::path& file, const JsonKeyError& e);

/// `document` (read from `file`) as a T; InputError naming the file and key otherwise.
template <typename T>
T result_from_json(const nlohmann::json& document, const std::filesystem::path& file) {
    T value;
    try {
        json_record::read(document, value);
    } catch (const JsonKeyError& e) {
        throw_key_error(file, e);
    }
    return value;
}

/// The result in `file`, as a T.
template <typename T>
T read_result_file(const std::filesystem::path& file) {
    return result_from_json<T>(parse_result_file(file), file);
}

/// Writes `document` to `file` atomically (io/atomic_file.hpp), indented by `indent`.
void write_result_file(const std::filesystem::path& file, const nlohmann::json& document,
                       int indent);

}  // namespace granpipe
