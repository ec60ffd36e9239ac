// The one reading of every numeric command-line flag: CLI11 validators that take the
// flag's text whole (no sign wrapped around, no exponent in an integer, no nan or inf)
// and within the flag's range, before CLI11 converts it. A flag that sets a scenario key
// has that key's range (docs/config.md): --seed as scenario.seed, --steps as
// scenario.steps. A refused flag is a CLI11 parse error: "--steps: must be an integer in
// [0, 9223372036854775807] (got '1e20')", exit status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

namespace granpipe::cli {

/// An integer in [lo, hi], written as digits with an optional sign.
CLI::Validator integer_in(std::int64_t lo,
                          std::int64_t hi = std::numeric_limits<std::int64_t>::max());

/// An unsigned integer in [lo, hi] (digits only: "-1" is refused, never wrapped).
CLI::Validator unsigned_in(std::uint64_t lo,
                           std::uint64_t hi = std::numeric_limits<std::uint64_t>::max());

/// Whether a real interval includes its ends.
enum class Ends { Closed, OpenLow, OpenHigh, Open };

/// A finite number in the interval from lo to hi (its ends as `ends` says).
CLI::Validator real_in(double lo, double hi, Ends ends = Ends::Closed);

/// A finite number >= 0 (seconds, lengths, thresholds without an upper bound).
CLI::Validator non_negative_real();

/// A seed: any unsigned 64-bit integer, as scenario.seed.
CLI::Validator seed_number();

/// A number of steps: an integer in [0, 1e15], as scenario.steps.
CLI::Validator step_count();

}  // namespace granpipe::cli
