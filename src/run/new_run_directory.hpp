// The directory of a new run: granpipe never writes a run into a directory that holds
// anything, so a run is never overwritten (`granpipe run --out`, `granpipe.run(out=)`).
#pragma once

#include <filesystem>
#include <string>

namespace granpipe {

/// Creates `dir` (and its parents) when it does not exist; accepts it when it is an empty
/// directory. Throws InputError, the message starting with `named_as` (how the user gave
/// it: "--out DIR", "out=DIR"), when it exists and is anything else.
void create_new_run_directory(const std::filesystem::path& dir, const std::string& named_as);

}  // namespace granpipe
