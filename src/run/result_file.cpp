#include "run/result_file.hpp"

#include <fmt/format.h>

#include <fstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace granpipe {

nlohmann::json parse_result_file(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(fmt::format("{}: cannot be read", file.string()));
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(fmt::format("{}: not a JSON document: {}", file.string(), e.what()));
    }
}

void throw_key_error(const std::filesystem::path& file, const JsonKeyError& e) {
    throw InputError(fmt::format("{}: {}", file.string(), e.what()));
}

void write_result_file(const std::filesystem::path& file, const nlohmann::json& document,
                       int indent) {
    write_file_atomically(file, document.dump(indent) + "\n");
}

}  // namespace granpipe
