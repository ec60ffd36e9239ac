// One run from start (or checkpoint) to end: builds the simulation, steps it, checks its
// health, records the samplers, snapshots and trajectories, checkpoints, reacts to
// SIGINT/SIGTERM, and writes final.csv and summary.json (last, so an incomplete run
// directory shows).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "run/analysis_report.hpp"
#include "run/run_in_progress.hpp"
#include "scenario/config.hpp"

namespace granpipe {

struct RunRequest {
    Config config;                            ///< resolved and validated
    std::filesystem::path directory;          ///< the run directory
    std::optional<std::int64_t> total_steps;  ///< override config.scenario.steps
    bool resume = false;                      ///< continue from directory/checkpoint.bin
    bool quiet = false;                       ///< no progress output
    bool figures = true;                      ///< draw figures at the end
    bool analysis = true;                     ///< run the analysis at the end
    AnalysisOptions analysis_options;         ///< of that analysis
};

/// Runs the request. Throws InputError for bad input found while building or resuming
/// (a resume checks everything before it changes the directory: run/resume.hpp),
/// BlowUpError when the simulation leaves physics (run/health_check.hpp: the directory
/// keeps the outputs up to the last healthy state and a checkpoint from before),
/// EnvironmentError when a file cannot be written.
/// A stop signal (SIGINT, SIGTERM) during the steps ends the run resumably: a checkpoint
/// and the outputs so far, no summary.json, exit code 128 + signal. During the analysis
/// and figures after a complete run, it ends them cleanly: summary.json is written (its
/// "analysis" and "figures" say "interrupted") and the exit code is 128 + signal.
RunOutcome execute_run(const RunRequest& request);

/// What execute_run does after the steps (`outcome` of run.run() or its finish_stepping):
/// the run's final outputs; if it is complete, its analysis and figures (as `request`
/// asks) and summary.json. Returns `outcome` with how the post-run went.
RunOutcome finish_run(RunInProgress& run, RunOutcome outcome, const RunRequest& request);

}  // namespace granpipe
