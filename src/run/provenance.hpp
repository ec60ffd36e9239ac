// Where, when and by which build a run was made, for summary.json: the build
// (run/build_info.hpp), the command line, the host, the OpenMP thread count and the UTC
// times of the run's start and end.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace granpipe {

struct RunProvenance {
    std::string git_commit;  ///< BuildInfo's: the full hash, or "unknown"
    bool git_dirty = false;
    std::string build_type;
    std::string compiler;
    std::vector<std::string> command_line;  ///< argv; empty when the program recorded none
    std::string host;                       ///< the host name, or "unknown"
    int threads = 0;                        ///< omp_get_max_threads() of the run
    std::string started_utc;                ///< ISO 8601, "2026-12-17T12:30:00Z"
    std::string ended_utc;
};

/// Remembers this process's argv for command_line(); main() calls it first.
void record_command_line(int argc, const char* const* argv);

/// The argv recorded, or none (a program that recorded none: a test, a library user).
const std::vector<std::string>& command_line();

/// The machine's host name, or "unknown".
std::string host_name();

/// `t` as "YYYY-MM-DDTHH:MM:SSZ" (UTC, whole seconds).
std::string utc_iso8601(std::chrono::system_clock::time_point t);

/// The provenance of a run of this process that started at `started` and ends now.
RunProvenance provenance_of_run(std::chrono::system_clock::time_point started);

}  // namespace granpipe
