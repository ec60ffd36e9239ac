#include "run/post_run.hpp"

#include <cstdio>

#include "run/figures.hpp"

namespace granpipe {

void post_run(const std::filesystem::path& run_dir, bool figures, bool analysis, bool quiet,
              const std::string& figure_format) {
    (void)analysis;  // wired to `granpipe analyze` once it lands
    if (figures) {
        FigureRequest request;
        request.format = figure_format;
        const auto files = make_figures(run_dir, request);
        if (!quiet) std::fprintf(stderr, "granpipe: %zu figures in %s/figures\n", files.size(), run_dir.c_str());
    }
}

}  // namespace granpipe
