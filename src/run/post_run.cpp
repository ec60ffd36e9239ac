#include "run/post_run.hpp"

#include <cstdio>
#include <exception>

#include "run/analysis_report.hpp"
#include "run/figures.hpp"

namespace granpipe {

PostRunResult post_run(const std::filesystem::path& run_dir, bool figures, bool analysis,
                       bool quiet, const std::string& figure_format,
                       const FunctionRef<bool()>& stop, const AnalysisOptions& analysis_options) {
    PostRunResult result;
    auto stopped = [&] { return stop && stop(); };
    if (analysis) {
        // First, so the energy figure can mark the transition. Sections that lack data say
        // so inside analysis.json; anything else is reported but does not fail the run.
        if (stopped()) {
            result.analysis = "interrupted";
        } else {
            try {
                result.report = write_run_analysis(run_dir, analysis_options);
                result.analysis = "done";
                if (!quiet)
                    std::fprintf(stderr, "granpipe: analysis in %s/analysis.json\n",
                                 run_dir.c_str());
            } catch (const std::exception& e) {
                result.analysis = "failed";
                result.analysis_failure = e.what();
                std::fprintf(stderr, "granpipe: warning: analysis failed: %s\n", e.what());
            }
        }
    }
    if (figures && !figures_built()) {
        // The run's data are complete; a build that draws can make the figures later.
        std::fprintf(stderr, "granpipe: warning: no figures: %s\n", kFiguresNotBuilt);
        return result;
    }
    if (figures) {
        if (stopped()) {
            result.figures = "interrupted";
            return result;
        }
        FigureRequest request;
        request.format = figure_format;
        request.analysis = result.report ? &*result.report : nullptr;
        const auto files = make_figures(run_dir, request);
        result.figures = "done";
        if (!quiet)
            std::fprintf(stderr, "granpipe: %zu figures in %s/figures\n", files.size(),
                         run_dir.c_str());
    }
    return result;
}

}  // namespace granpipe
