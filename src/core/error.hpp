// Errors the user can fix (bad scenario, bad file): reported in one line, exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace granpipe {

/// Bad input: a scenario key, a value out of range, a missing or malformed file.
/// The message names the problem completely (file, key, line, allowed range).
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Exit status for InputError, as documented in the README.
inline constexpr int kExitBadInput = 2;

}  // namespace granpipe
