// Where a run writes: a fresh directory, never an existing non-empty one, removed again
// if the run fails on bad input before it starts.
#pragma once

#include <filesystem>
#include <string>

namespace granpipe::cli {

/// `requested` if given (must not exist or be empty), else runs/<name>-<UTC stamp>
/// with a counter suffix if that exists. Creates it.
std::filesystem::path create_run_directory(const std::string& requested,
                                           const std::string& scenario_name);

}  // namespace granpipe::cli
