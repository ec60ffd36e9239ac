// One run from start (or checkpoint) to end: builds the simulation, steps it, checks its
// health, records the samplers, snapshots and trajectories, checkpoints, reacts to
// SIGINT/SIGTERM, and writes final.csv and summary.json (last, so an incomplete run
// directory shows).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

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
};

struct RunOutcome {
    int exit_code = 0;            ///< 0, or 128 + signal when interrupted
    bool complete = false;        ///< every step was run (the analysis may be interrupted)
    std::int64_t first_step = 0;  ///< the step the run started from
    std::int64_t last_step = 0;   ///< the step it reached
    double wall_s = 0.0;          ///< seconds spent stepping
    Config config;  ///< the configuration the run used (from the checkpoint on resume)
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

}  // namespace granpipe
