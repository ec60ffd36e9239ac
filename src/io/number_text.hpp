// Numbers as text for every table granpipe writes or reads: doubles in the shortest
// form that reads back to the same bits, and strict parsing (the whole field must be
// a number).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace granpipe {

/// Shortest round-trip decimal form ("0.01", "1e-05", "-0", "inf", "nan").
std::string format_double(double value);

/// The whole of `text` (surrounding blanks allowed, a leading '+' allowed) as a
/// double, or nullopt.
std::optional<double> parse_double(std::string_view text);

/// As parse_double, but nullopt for nan and +-inf too: every number read from an input
/// file goes through this (a NaN position used to reach the engine).
std::optional<double> parse_finite_double(std::string_view text);

/// The whole of `text` as a 64-bit integer, or nullopt (also when out of range).
std::optional<std::int64_t> parse_int64(std::string_view text);

/// The whole of `text` as an unsigned 64-bit integer: digits only (no sign, no
/// exponent), nullopt when out of range; "-1" is refused, never wrapped around.
std::optional<std::uint64_t> parse_uint64(std::string_view text);

/// `text` without leading and trailing spaces, tabs and carriage returns.
std::string_view trim_blanks(std::string_view text);

}  // namespace granpipe
