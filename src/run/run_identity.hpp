// Which run a run directory holds. A run id is drawn when the run is created and kept in
// run.json (written first), in every checkpoint and in summary.json; a resume refuses a
// checkpoint whose id is not the directory's, so that two runs' rows never mix. The id
// enters no table, state or trajectory file: two runs of one scenario and seed still
// write the same bytes there.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "scenario/config.hpp"

namespace granpipe {

struct RunIdentity {
    std::string run_id;    ///< 32 hexadecimal digits, random
    std::string scenario;  ///< scenario.name
    std::uint64_t seed = 0;
};

/// A new identity for a run of this scenario (a fresh random id).
RunIdentity new_run_identity(const Config& config);

/// Writes `dir`/run.json atomically.
void write_run_identity(const std::filesystem::path& dir, const RunIdentity& identity);

/// Reads `dir`/run.json; throws InputError when it is missing or malformed.
RunIdentity read_run_identity(const std::filesystem::path& dir);

/// "run <id> (scenario '<name>', seed <seed>)", for messages.
std::string describe(const RunIdentity& identity);

}  // namespace granpipe
