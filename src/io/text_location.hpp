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
    /// The finite number in `word`, or an error naming the field `what` (nan and inf
    /// are refused: no file may bring a non-finite number into a run).
    double number(std::string_view word, std::string_view what) const {
        if (const auto v = parse_finite_double(word)) return *v;
        fail(fmt::format("{}: {}: '{}'", what,
                         parse_double(word) ? "not a finite number" : "not a number", word));
    }
    /// The integer in `word` within [lo, hi], or an error naming the field `what`.
    std::int64_t integer_in(std::string_view word, std::string_view what, std::int64_t lo,
                            std::int64_t hi) const {
        const std::int64_t v = integer(word, what);
        if (v < lo || v > hi) fail(fmt::format("{} must be in [{}, {}] (got {})", what, lo, hi, v));
        return v;
    }
    /// The integer in `word`, or an error naming the field `what`.
    std::int64_t integer(std::string_view word, std::string_view what) const {
        const auto v = parse_int64(word);
        if (!v) fail(fmt::format("{}: not an integer: '{}'", what, word));
        return *v;
    }
};

}  // namespace granpipe
