// `granpipe bench` in a granpipe built without the bench suite (GRANPIPE_BUILD_BENCH=OFF):
// built instead of cmd_bench.cpp (src/cli/CMakeLists.txt), it says so with exit status 3
// whatever the flags.
#include "cli/commands.hpp"
#include "core/error.hpp"

namespace granpipe::cli {

void add_bench_command(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("bench", "Time the standard systems (not in this build)");
    cmd->allow_extras();
    cmd->callback([&action] {
        action = []() -> int {
            throw EnvironmentError(
                "granpipe bench: this granpipe has no bench suite: it was built with "
                "GRANPIPE_BUILD_BENCH=OFF; configure with -DGRANPIPE_BUILD_BENCH=ON to time it");
        };
    });
}

}  // namespace granpipe::cli
