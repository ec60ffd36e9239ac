// What follows a completed run: the analysis (analysis.json) and the figures.
#pragma once

#include <filesystem>
#include <string>

namespace granpipe {

void post_run(const std::filesystem::path& run_dir, bool figures, bool analysis, bool quiet,
              const std::string& figure_format = "png");

}  // namespace granpipe
