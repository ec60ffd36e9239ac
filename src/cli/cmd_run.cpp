// `granpipe run [NAME|FILE] [--set k=v]... [--steps N] [--seed S] [--out DIR]` and
// `granpipe run --resume DIR [--steps N]`.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_directory.hpp"
#include "cli/scenario_options.hpp"
#include "core/error.hpp"
#include "run/run_driver.hpp"
#include "run/run_files.hpp"
#include "run/signals.hpp"
#include "run/test_signal.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

namespace {

struct RunOptions {
    ScenarioOptions scenario;
    std::string out;
    std::string resume;
    bool quiet = false;
    bool no_figures = false;
    bool no_analysis = false;
};

void print_summary(const fs::path& dir, const RunOutcome& o, const Config& c) {
    const double steps = static_cast<double>(o.last_step - o.first_step);
    const double rate = o.wall_s > 0 ? steps / o.wall_s : 0.0;
    std::printf(
        "granpipe: %s, %s steps %lld -> %lld (t = %.4g s) in %.1f s: %.0f steps/s, %.3g "
        "grain-steps/s\n",
        c.scenario.name.c_str(), o.complete ? "ran" : "interrupted at",
        static_cast<long long>(o.first_step), static_cast<long long>(o.last_step),
        static_cast<double>(o.last_step) * c.integration.dt_s, o.wall_s, rate,
        rate * c.grains.count);
    std::printf("granpipe: results in %s/ (energies.csv, density.csv, final.csv, %s)\n",
                dir.c_str(), o.complete ? "figures/, summary.json, index.html" : "checkpoint.bin");
    if (!o.complete) {
        std::printf("granpipe: continue with: granpipe run --resume %s\n", dir.c_str());
    } else if (o.exit_code != 0) {
        std::printf(
            "granpipe: the run is complete; its analysis and figures were interrupted: "
            "granpipe analyze %s, granpipe plot %s\n",
            dir.c_str(), dir.c_str());
    }
}

int run(const RunOptions& opt) {
    // Before anything is written: a stop signal from here on ends the run resumably
    // (the default action would kill it with a half-made directory).
    install_stop_handlers();
    test_signal::at(test_signal::Point::Start);
    RunRequest request;
    request.quiet = opt.quiet;
    if (!opt.resume.empty()) {
        request.directory = opt.resume;
        request.resume = true;
        require_run_files(request.directory, "--resume", {run_files::kCheckpoint});
        request.total_steps = opt.scenario.steps;
    } else {
        request.config = resolve(opt.scenario, true);
        request.directory = create_run_directory(opt.out, request.config.scenario.name);
    }
    request.figures = !opt.no_figures;
    request.analysis = !opt.no_analysis;
    RunOutcome outcome;
    try {
        outcome = execute_run(request);
    } catch (const InputError&) {
        // Bad input found while building (an initial-state file, grains that do not
        // fit): leave no half-made run directory behind.
        if (!request.resume) fs::remove_all(request.directory);
        throw;
    }
    print_summary(request.directory, outcome, outcome.config);
    return outcome.exit_code;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
    auto opt = std::make_shared<RunOptions>();
    auto* cmd = app.add_subcommand("run", "Run a scenario (default: the paper's, poschel1992)");
    add_scenario_options(*cmd, opt->scenario);
    cmd->add_option("--out", opt->out, "run directory (default: runs/<scenario>-<UTC time>)");
    cmd->add_option("--resume", opt->resume,
                    "continue the run in this directory from its checkpoint")
        ->excludes("--out")
        ->excludes("--set")
        ->excludes("--seed");
    cmd->add_flag("--quiet,-q", opt->quiet, "no progress output");
    cmd->add_flag("--no-figures", opt->no_figures, "do not draw figures at the end");
    cmd->add_flag("--no-analysis", opt->no_analysis, "do not analyse the run at the end");
    cmd->callback([&action, opt] { action = [opt] { return run(*opt); }; });
}

}  // namespace granpipe::cli
