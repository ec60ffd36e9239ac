// What follows a completed run: the analysis (analysis.json) and the figures. A stop
// signal (Ctrl-C) ends it cleanly between its parts: the run itself is complete, and
// what was not done yet is redone by `granpipe analyze` / `granpipe plot`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/function_ref.hpp"
#include "run/analysis_report.hpp"

namespace granpipe {

/// How each part of the post-run went: "done", "skipped" (not asked for, or figures by a
/// granpipe that draws none: run/figures.hpp), "failed" (the analysis only: reported, it
/// does not fail the run) or "interrupted".
struct PostRunResult {
    std::string analysis = "skipped";
    std::string figures = "skipped";
    std::optional<AnalysisReport> report;  ///< the analysis, when it was "done"
    std::string analysis_failure;          ///< why it "failed"
    bool interrupted() const { return analysis == "interrupted" || figures == "interrupted"; }
};

/// `stop`, when given, is asked before each part (the analysis, the run's figures, the
/// analysis figures); once it answers true, the parts not begun are "interrupted".
PostRunResult post_run(const std::filesystem::path& run_dir, bool figures, bool analysis,
                       bool quiet, const std::string& figure_format = "png",
                       const FunctionRef<bool()>& stop = {},
                       const AnalysisOptions& analysis_options = {});

}  // namespace granpipe
