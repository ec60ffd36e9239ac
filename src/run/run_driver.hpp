// One run from start (or checkpoint) to end: builds the simulation, steps it, records
// the samplers, snapshots and trajectories, checkpoints, reacts to SIGINT/SIGTERM, and
// writes final.csv and summary.json (last, so an incomplete run directory shows).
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
    std::int64_t first_step = 0;  ///< the step the run started from
    std::int64_t last_step = 0;   ///< the step it reached
    double wall_s = 0.0;          ///< seconds spent stepping
    Config config;  ///< the configuration the run used (from the checkpoint on resume)
};

/// Runs the request. Throws InputError for bad input discovered while building.
RunOutcome execute_run(const RunRequest& request);

}  // namespace granpipe
