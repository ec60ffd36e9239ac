// Where a line-oriented reader is in its input (source name and line number), and the
// errors it raises there: "<source>:<line>: <message>" as granpipe::InputError. Shared
// by the LAMMPS data and dump readers.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "io/number_text.hpp"

namespace granpipe {

struct TextLocation {
    std::string source;
    std::size_t line = 0;

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(fmt::format("{}:{}: {}", source, line, message));
    }
    /// The number in `word`, or an error naming the field `what`.
    double number(std::string_view word, std::string_view what) const {
        const auto v = parse_double(word);
        if (!v) fail(fmt::format("{}: not a number: '{}'", what, word));
        return *v;
    }
    /// The integer in `word`, or an error naming the field `what`.
    std::int64_t integer(std::string_view word, std::string_view what) const {
        const auto v = parse_int64(word);
        if (!v) fail(fmt::format("{}: not an integer: '{}'", what, word));
        return *v;
    }
};

}  // namespace granpipe
