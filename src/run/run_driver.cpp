#include "run/run_driver.hpp"

#include <cstdio>

#include "run/report_html.hpp"
#include "run/resume.hpp"
#include "run/signals.hpp"
#include "run/test_signal.hpp"
#include "scenario/config_validate.hpp"

namespace granpipe {

RunOutcome finish_run(RunInProgress& run, RunOutcome outcome, const RunRequest& request) {
    const Config& config = run.config();
    run.finish_outputs();
    if (outcome.exit_code != 0) return outcome;  // no summary.json: the run is incomplete

    // The run is complete. A stop signal now ends the analysis and figures cleanly: the
    // summary says which were not made, and the exit status says the command was
    // interrupted.
    test_signal::at(test_signal::Point::PostRun);
    auto stop_requested = [] { return pending_stop_signal() != 0; };
    outcome.post_run = post_run(request.directory, request.figures && config.output.figures,
                                request.analysis, request.quiet, config.output.figure_format,
                                stop_requested, request.analysis_options);
    if (const int sig = pending_stop_signal(); sig != 0) outcome.exit_code = 128 + sig;
    run.write_summary(outcome);
    // Last: the page shows the summary, the analysis and the figures just written. The run
    // is complete without it (`granpipe plot` writes it again), so a failure only warns.
    try {
        write_report(request.directory, ReportKind::Run);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granpipe: warning: no %s: %s\n", kReportFile, e.what());
    }
    return outcome;
}

RunOutcome execute_run(const RunRequest& request) {
    install_stop_handlers();  // idempotent; the CLI installs them before the directory exists
    const std::filesystem::path& dir = request.directory;
    std::optional<RunInProgress> run;
    if (request.resume) {
        ResumePlan plan = prepare_resume(dir, request.total_steps);
        for (const std::string& w : collect_warnings(plan.config)) {
            std::fprintf(stderr, "granpipe: warning: %s\n", w.c_str());
        }
        run.emplace(dir, std::move(plan));
    } else {
        Config config = request.config;
        if (request.total_steps) config.scenario.steps = *request.total_steps;
        run.emplace(dir, config);
    }
    return finish_run(*run, run->run(request.quiet), request);
}

}  // namespace granpipe
