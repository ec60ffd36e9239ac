#include "run/build_info.hpp"

#include <fmt/format.h>

// The only file that includes the generated header (cmake/GranpipeBuildInfo.cmake): a new
// commit compiles this file again, nothing else.
#include "granpipe_build_info.hpp"

namespace granpipe {

namespace {

constexpr std::size_t kShortHash = 7;

}  // namespace

const BuildInfo& build_info() {
    static const BuildInfo info{GRANPIPE_VERSION, GRANPIPE_GIT_COMMIT, GRANPIPE_GIT_DIRTY,
                                GRANPIPE_BUILD_TYPE, GRANPIPE_COMPILER};
    return info;
}

std::string describe_commit(const BuildInfo& info) {
    if (info.git_commit == "unknown") return info.git_commit;
    return info.git_commit.substr(0, kShortHash) + (info.git_dirty ? "-dirty" : "");
}

std::string version_text(const BuildInfo& info) {
    return fmt::format("granpipe {}\ncommit: {}\nbuild type: {}\ncompiler: {}", info.version,
                       describe_commit(info), info.build_type, info.compiler);
}

}  // namespace granpipe
