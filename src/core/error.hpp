// The errors granpipe reports, each with its exit status (README.md, "Exit status").
//   0    success
//   1    an internal error (a bug: please report it)
//   2    bad input the user can fix: a scenario key, a value out of range, a malformed or
//        missing input file, a checkpoint that belongs to another run
//   3    the environment: a file or directory that cannot be written or read (permissions,
//        a full disk, a name too long, a directory where a file should be, a missing tool)
//   4    the simulation blew up: a non-finite value, a grain outside the pipe, an overlap
//        or a kinetic energy no physical run can have (the run directory keeps the
//        outputs up to the last good sample and a checkpoint from before)
//   128 + signal   interrupted by SIGINT (130) or SIGTERM (143), resumable
// Each is reported in one line naming the problem completely.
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

/// The machine refused: a path that cannot be created, written or read, a full disk, a
/// tool that is not installed. The message names the path (or tool) and what to do.
class EnvironmentError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The simulation left physics: the message names the step, the grain id and the
/// quantity that was out of bounds.
class BlowUpError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kExitInternal = 1;
/// Exit status for InputError, as documented in the README.
inline constexpr int kExitBadInput = 2;
/// Exit status for EnvironmentError.
inline constexpr int kExitEnvironment = 3;
/// Exit status for BlowUpError.
inline constexpr int kExitBlowUp = 4;

}  // namespace granpipe
