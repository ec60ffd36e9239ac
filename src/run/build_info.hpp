// Which build of granpipe this is: its version, the git commit of the source it was built
// from, the build type and the compiler. `granpipe --version` prints it and summary.json
// records it, so that a result can be traced to the code that made it.
#pragma once

#include <string>

namespace granpipe {

struct BuildInfo {
    std::string version;     ///< the project's version, "0.1.0"
    std::string git_commit;  ///< the full hash of HEAD at build time, or "unknown"
    bool git_dirty = false;  ///< tracked files had uncommitted changes at build time
    std::string build_type;  ///< CMAKE_BUILD_TYPE: "Release", "Debug", ...
    std::string compiler;    ///< "GNU 12.2.0"
};

/// This build's.
const BuildInfo& build_info();

/// The commit as `--version` shows it: the short hash, "-dirty" appended when the tree
/// had uncommitted changes; "unknown" outside a git checkout.
std::string describe_commit(const BuildInfo& info);

/// The text of `granpipe --version`: "granpipe VERSION" on its first line (the line
/// help2man reads), then the commit, the build type and the compiler.
std::string version_text(const BuildInfo& info);

}  // namespace granpipe
