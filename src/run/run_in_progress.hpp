// One run in its directory while it steps: builds (or restores) the simulation, steps it
// from one due output to the next, checks its health, records the samplers, snapshots and
// trajectories, checkpoints, stops at SIGINT/SIGTERM, and ends with final.csv, final.data
// and summary.json. execute_run (run/run_driver.hpp) drives one; twin runs step two side
// by side (run/twin.hpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "core/function_ref.hpp"
#include "engine/simulation.hpp"
#include "run/health_check.hpp"
#include "run/post_run.hpp"
#include "run/progress.hpp"
#include "run/resume.hpp"
#include "run/run_identity.hpp"
#include "run/samplers.hpp"
#include "run/trajectories.hpp"
#include "scenario/config.hpp"

namespace granpipe {

struct RunOutcome {
    int exit_code = 0;            ///< 0, or 128 + signal when interrupted
    bool complete = false;        ///< every step was run (the analysis may be interrupted)
    std::int64_t first_step = 0;  ///< the step the run started from
    std::int64_t last_step = 0;   ///< the step it reached
    double wall_s = 0.0;          ///< seconds spent stepping
    std::chrono::system_clock::time_point started_at{};  ///< when the stepping began
    Config config;           ///< the configuration the run used (from the checkpoint on resume)
    PostRunResult post_run;  ///< the analysis and figures after a complete run
};

class RunInProgress {
  public:
    /// A change to the initial state made before anything of it is checked or recorded
    /// (twin runs: one grain moved, then the motion history restarted).
    using InitialState = FunctionRef<void(Simulation&)>;

    /// A new run: run.json first, then the state at step 0 (`prepare` applied), checked,
    /// its outputs and a first checkpoint (so that the directory can be resumed from the
    /// start). InputError for a state that is bad from the start.
    RunInProgress(const std::filesystem::path& dir, const Config& config,
                  InitialState prepare = {});

    /// A resumed run: everything was read and checked (prepare_resume); from here the
    /// directory changes. The trajectories first (a malformed dump is refused before
    /// the run's own files change), then summary.json goes (the run is incomplete
    /// again), config.toml takes the new total of steps and the tables are rewritten
    /// up to the checkpoint.
    RunInProgress(const std::filesystem::path& dir, ResumePlan plan);

    /// Starts the clock and the progress display (none when quiet).
    void start(bool quiet);
    /// Steps to `step` (at most the scenario's last), recording every output that falls
    /// due on the way; ends early at a stop signal. After a blow-up the outputs end at the
    /// last healthy state, summary.json says so, and BlowUpError is thrown.
    void advance_to(std::int64_t step);
    /// How the stepping went: the last state checked, complete or interrupted, the time.
    RunOutcome finish_stepping();
    /// start, advance_to the last step, finish_stepping.
    RunOutcome run(bool quiet);

    /// The last checkpoint, the tables and trajectories renamed into place, final.csv and
    /// final.data.
    void finish_outputs();
    /// summary.json of a complete run, with how its analysis and figures went.
    void write_summary(const RunOutcome& outcome);

    const Config& config() const { return config_; }
    const Simulation& simulation() const { return *sim_; }
    std::int64_t last_step() const;

  private:
    void write_config();
    void record();
    void write_checkpoint_now();
    bool writes_more_than_rows(std::int64_t step) const;
    void check();
    [[noreturn]] void blow_up(const BlowUpError& e);

    std::filesystem::path dir_;
    Config config_;
    std::string config_toml_;
    RunIdentity identity_;
    std::optional<Simulation> sim_;
    std::optional<HealthCheck> health_;
    std::optional<Samplers> samplers_;
    std::optional<Trajectories> trajectories_;
    std::int64_t checkpoint_step_ = 0;
    std::int64_t last_good_step_ = 0;
    RunOutcome outcome_;
    std::optional<Progress> progress_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace granpipe
