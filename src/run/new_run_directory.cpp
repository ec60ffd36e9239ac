#include "run/new_run_directory.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace granpipe {

namespace fs = std::filesystem;

void create_new_run_directory(const fs::path& dir, const std::string& named_as) {
    if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir))) {
        throw InputError(fmt::format(
            "{}: exists and is not an empty directory (granpipe never overwrites a run; "
            "`granpipe run --resume {}` continues it)",
            named_as, dir.string()));
    }
    fs::create_directories(dir);
}

}  // namespace granpipe
