#include "run/provenance.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <array>

#include "run/build_info.hpp"

namespace granpipe {

namespace {

std::vector<std::string>& recorded_command_line() {
    static std::vector<std::string> argv;
    return argv;
}

}  // namespace

void record_command_line(int argc, const char* const* argv) {
    recorded_command_line().assign(argv, argv + argc);
}

const std::vector<std::string>& command_line() {
    return recorded_command_line();
}

std::string host_name() {
    std::array<char, 256> name{};
    if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "unknown";
    return name.data();
}

std::string utc_iso8601(std::chrono::system_clock::time_point t) {
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}",
                       fmt::gmtime(std::chrono::system_clock::to_time_t(t)));
}

RunProvenance provenance_of_run(std::chrono::system_clock::time_point started) {
    const BuildInfo& build = build_info();
    RunProvenance p;
    p.git_commit = build.git_commit;
    p.git_dirty = build.git_dirty;
    p.build_type = build.build_type;
    p.compiler = build.compiler;
    p.command_line = command_line();
    p.host = host_name();
    p.threads = omp_get_max_threads();
    p.started_utc = utc_iso8601(started);
    p.ended_utc = utc_iso8601(std::chrono::system_clock::now());
    return p;
}

}  // namespace granpipe
