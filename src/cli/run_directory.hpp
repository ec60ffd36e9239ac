// Run directories: where a run writes (a fresh directory, never an existing non-empty
// one, removed again if the run fails on bad input before it starts), and what a command
// that reads one finds there (for a message that says what is there and what is missing,
// e.g. after a SIGKILL before the first checkpoint).
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace granpipe::cli {

/// `requested` if given (must not exist or be empty), else runs/<name>-<UTC stamp>
/// with a counter suffix if that exists. Creates it.
std::filesystem::path create_run_directory(const std::string& requested,
                                           const std::string& scenario_name);

/// One paragraph on `dir`: the files a run writes that are there, those only there
/// unfinished (`<name>.part`: being written, or cut off by a kill), those missing, the
/// other entries, and what state of a run that is, with what to do next.
std::string describe_run_directory(const std::filesystem::path& dir);

/// Throws InputError "<use> <dir>: needs <files>, ... <describe_run_directory>" unless
/// every one of `needed` (names from run/run_files.hpp) is in `dir` as a finished file.
/// `use` names the command, e.g. "--resume" or "plot".
void require_run_files(const std::filesystem::path& dir, std::string_view use,
                       std::initializer_list<const char*> needed);

}  // namespace granpipe::cli
