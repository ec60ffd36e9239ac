#include "cli/run_directory.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>

#include "core/error.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

fs::path create_run_directory(const std::string& requested, const std::string& scenario_name) {
    if (!requested.empty()) {
        const fs::path dir(requested);
        if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir))) {
            throw InputError(fmt::format(
                "--out {}: exists and is not an empty directory (granpipe never overwrites a run; "
                "use --resume {} to continue it)",
                requested, requested));
        }
        fs::create_directories(dir);
        return dir;
    }
    const std::time_t now = std::time(nullptr);
    const std::string stamp = fmt::format("{:%Y%m%d-%H%M%S}", fmt::gmtime(now));
    const fs::path base = fs::path("runs") / fmt::format("{}-{}", scenario_name, stamp);
    fs::path dir = base;
    for (int k = 2; fs::exists(dir); ++k) dir = base.string() + fmt::format("-{}", k);
    fs::create_directories(dir);
    return dir;
}

}  // namespace granpipe::cli
