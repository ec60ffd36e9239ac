// `granpipe plot DIR [--format png|svg|pdf] [--movie]`: (re)draws all of a run's figures,
// the analysis figures included: from analysis.json when it is as new as the run's data,
// else after running the analysis (which writes analysis.json, as `granpipe analyze`);
// then the directory's index.html.
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/run_directory.hpp"
#include "core/error.hpp"
#include "run/analysis_report.hpp"
#include "run/figures.hpp"
#include "run/report_html.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"

namespace granpipe::cli {

namespace {

namespace fs = std::filesystem;

/// Whether analysis.json exists and is not older than any of the run's tables.
bool analysis_is_current(const fs::path& dir) {
    std::error_code ec;
    const auto written = fs::last_write_time(dir / run_files::kAnalysis, ec);
    if (ec) return false;
    for (const char* table :
         {run_files::kEnergies, run_files::kDensity, run_files::kProfile, run_files::kWindows}) {
        const auto t = fs::last_write_time(dir / table, ec);
        if (!ec && t > written) return false;
    }
    return true;
}

/// The run's analysis, read or made (again, when analysis.json is not one this granpipe
/// reads, saying why); none when it cannot be made (the run's own figures are still drawn,
/// and the reason is printed).
std::optional<AnalysisReport> analysis_for(const fs::path& dir) {
    if (analysis_is_current(dir)) {
        try {
            return read_analysis_report(dir / run_files::kAnalysis);
        } catch (const InputError& e) {
            std::fprintf(stderr, "granpipe: %s: analysing again\n", e.what());
        }
    } else {
        std::fprintf(stderr, "granpipe: %s/%s is missing or older than the run's data: analysing\n",
                     dir.c_str(), run_files::kAnalysis);
    }
    try {
        return write_run_analysis(dir);
    } catch (const EnvironmentError&) {
        throw;  // the figures could not be written either
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granpipe: warning: no analysis figures: %s\n", e.what());
        return std::nullopt;
    }
}

}  // namespace

void add_plot_command(CLI::App& app, Action& action) {
    struct Options {
        std::string dir;
        FigureRequest request;
    };
    auto opt = std::make_shared<Options>();
    auto* cmd = app.add_subcommand("plot", "Draw the figures of a run directory");
    cmd->add_option("dir", opt->dir, "run directory")->required();
    cmd->add_option("--format", opt->request.format, "png, svg or pdf")
        ->check(CLI::IsMember({"png", "svg", "pdf"}))
        ->capture_default_str();
    cmd->add_flag("--movie", opt->request.movie, "also make figures/flow.mp4 from the snapshots");
    cmd->callback([&action, opt] {
        action = [opt] {
            require_run_files(opt->dir, "plot",
                              {run_files::kConfig, run_files::kEnergies, run_files::kDensity});
            require_figure_tools(opt->request);
            const std::optional<AnalysisReport> analysis = analysis_for(opt->dir);
            FigureRequest request = opt->request;
            request.analysis = analysis ? &*analysis : nullptr;
            for (const auto& f : make_figures(opt->dir, request)) std::printf("%s\n", f.c_str());
            std::printf("%s\n", write_report(opt->dir, ReportKind::Run).c_str());
            return 0;
        };
    });
}

}  // namespace granpipe::cli
