#include "run/run_driver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "engine/system_builder.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_state.hpp"
#include "io/initial_state.hpp"
#include "observe/energies.hpp"
#include "run/checkpoint.hpp"
#include "run/final_lammps_data.hpp"
#include "run/health_check.hpp"
#include "run/post_run.hpp"
#include "run/progress.hpp"
#include "run/resume.hpp"
#include "run/run_files.hpp"
#include "run/run_identity.hpp"
#include "run/samplers.hpp"
#include "run/schedule.hpp"
#include "run/signals.hpp"
#include "run/test_signal.hpp"
#include "run/trajectories.hpp"
#include "scenario/config_validate.hpp"
#include "scenario/config_writer.hpp"

namespace granpipe {

namespace {

namespace fs = std::filesystem;

/// The longest stretch of steps between two looks at progress.
constexpr std::int64_t kMaxStretch = 256;

/// The run's system, generated or from its state file (io/initial_state.hpp); `config`
/// becomes what runs (a state file's grain count).
Simulation start_simulation(Config& config) {
    BuiltSystem built = build_run_system(config);
    for (const std::string& w : built.warnings)
        std::fprintf(stderr, "granpipe: warning: %s\n", w.c_str());
    config = built.config;
    return make_simulation(std::move(built));
}

void write_snapshot(const fs::path& dir, const Simulation& sim) {
    fs::create_directories(dir / run_files::kSnapshots);
    const auto name = fmt::format("step_{:010d}.csv", sim.step_count());
    write_state_csv(dir / run_files::kSnapshots / name,
                    particles_to_table(sim.particles(), sim.params().length_m), true);
}

/// How a run ended, for summary.json.
struct Ending {
    std::string status = "complete";  // "complete" or "blew_up"
    PostRunResult post_run;
    std::string blow_up;  // the message, when it blew up
};

void write_summary(const fs::path& dir, const Config& config, const RunIdentity& identity,
                   const Simulation& sim, const RunOutcome& outcome, const Ending& ending) {
    const double steps = static_cast<double>(outcome.last_step - outcome.first_step);
    const double rate = outcome.wall_s > 0.0 ? steps / outcome.wall_s : 0.0;
    const Particles& p = sim.particles();
    nlohmann::json j;
    j["granpipe_version"] = GRANPIPE_VERSION;
    j["run_id"] = identity.run_id;
    j["status"] = ending.status;
    j["scenario"] = config.scenario.name;
    j["seed"] = config.scenario.seed;
    j["steps"] = outcome.last_step;
    j["planned_steps"] = config.scenario.steps;
    j["started_from_step"] = outcome.first_step;
    j["time_s"] = static_cast<double>(outcome.last_step) * config.integration.dt_s;
    j["grains"] = p.n_grains;
    j["wall_grains"] = p.n_walls;
    j["integrator"] = config.integration.integrator == IntegratorKind::Gear ? "gear" : "verlet";
    j["dt_s"] = config.integration.dt_s;
    j["wall_time_s"] = outcome.wall_s;
    j["steps_per_s"] = rate;
    j["grain_steps_per_s"] = rate * static_cast<double>(p.n_grains);
    j["neighbor_rebuilds"] = sim.neighbors().rebuilds();
    j["total_grain_mass_kg"] = total_grain_mass(p);
    if (ending.status == "blew_up") {
        j["blow_up"] = ending.blow_up;
    } else {
        const Energies e = compute_energies(p);
        j["final_e_kin_J"] = e.kinetic;
        j["final_e_rot_J"] = e.rotational;
        j["analysis"] = ending.post_run.analysis;
        j["figures"] = ending.post_run.figures;
    }
    write_file_atomically(dir / run_files::kSummary, j.dump(2) + "\n");
}

/// One run in its directory: what steps it, checks it and writes its outputs.
class RunInProgress {
  public:
    /// A new run: run.json first, then the state at step 0, checked, its outputs and a
    /// first checkpoint (so that the directory can be resumed from the start).
    RunInProgress(const fs::path& dir, const Config& config) : dir_(dir), config_(config) {
        identity_ = new_run_identity(config_);
        write_run_identity(dir_, identity_);
        sim_.emplace(start_simulation(config_));
        health_.emplace(config_, HealthCheck(config_, {}).reference_of(*sim_));
        try {
            health_->check(*sim_);
        } catch (const BlowUpError& e) {
            throw InputError(fmt::format("the initial state: {}", e.what()));
        }
        write_config();
        samplers_.emplace(dir_, config_);
        trajectories_.emplace(dir_, config_, std::nullopt);
        record();
        write_checkpoint_now();
        samplers_->mark();
    }

    /// A resumed run: everything was read and checked (prepare_resume); from here the
    /// directory changes. The trajectories first (a malformed dump is refused before
    /// the run's own files change), then summary.json goes (the run is incomplete
    /// again), config.toml takes the new total of steps and the tables are rewritten
    /// up to the checkpoint.
    RunInProgress(const fs::path& dir, ResumePlan plan)
        : dir_(dir), config_(plan.config), identity_(plan.identity) {
        sim_.emplace(std::move(*plan.simulation));
        health_.emplace(config_, plan.checkpoint.reference);
        checkpoint_step_ = plan.checkpoint.step;
        trajectories_.emplace(dir_, config_, plan.checkpoint.step);
        fs::remove(dir_ / run_files::kSummary);
        write_config();
        samplers_.emplace(config_, std::move(plan.tables));
    }

    RunOutcome run(bool quiet);
    /// The last checkpoint, the tables and trajectories renamed into place, final.csv and final.data.
    void finish_outputs();
    void write_summary_now(const RunOutcome& outcome, const Ending& ending) {
        write_summary(dir_, config_, identity_, *sim_, outcome, ending);
    }
    const Config& config() const { return config_; }

  private:
    void write_config() {
        config_toml_ = to_toml(config_);
        write_file_atomically(dir_ / run_files::kConfig, config_toml_);
    }
    /// The rows, frames and snapshot due at the current step.
    void record() {
        samplers_->sample(*sim_);
        trajectories_->record(*sim_);
        const std::int64_t snap_every = config_.output.snapshot_every;
        if (snap_every > 0 && sim_->step_count() % snap_every == 0) write_snapshot(dir_, *sim_);
    }
    void write_checkpoint_now() {
        samplers_->flush();  // every row up to the checkpoint is on disk before it
        trajectories_->flush();
        write_checkpoint(
            dir_ / run_files::kCheckpoint,
            capture_checkpoint(*sim_, config_toml_, identity_.run_id, health_->reference()));
        checkpoint_step_ = sim_->step_count();
    }
    /// Whether anything but table rows falls due at `step` (these are written only of
    /// checked states; rows written since the last check are dropped after a blow-up).
    bool writes_more_than_rows(std::int64_t step) const {
        const auto& o = config_.output;
        auto due = [&](std::int64_t every) { return every > 0 && step % every == 0; };
        return due(o.snapshot_every) || due(o.trajectory_every) || due(o.checkpoint_every);
    }
    [[noreturn]] void blow_up(const BlowUpError& e, RunOutcome& outcome);

    fs::path dir_;
    Config config_;
    std::string config_toml_;
    RunIdentity identity_;
    std::optional<Simulation> sim_;
    std::optional<HealthCheck> health_;
    std::optional<Samplers> samplers_;
    std::optional<Trajectories> trajectories_;
    std::int64_t checkpoint_step_ = 0;
    std::int64_t last_good_step_ = 0;
};

RunOutcome RunInProgress::run(bool quiet) {
    RunOutcome outcome;
    outcome.config = config_;
    outcome.first_step = sim_->step_count();
    last_good_step_ = outcome.first_step;
    const std::int64_t last = std::max(config_.scenario.steps, outcome.first_step);
    sim_->watch_runaway(health_->runaway_displacement_m());

    Progress progress(outcome.first_step, last, quiet);
    const auto start = std::chrono::steady_clock::now();
    const std::int64_t ckpt_every = config_.output.checkpoint_every;
    const std::int64_t snap_every = config_.output.snapshot_every;
    auto stop_requested = [] { return pending_stop_signal() != 0; };
    auto elapsed_s = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // A healthy state: the rows so far are good. Else the run ends here (blow_up).
    auto check = [&] {
        try {
            health_->check(*sim_);
        } catch (const BlowUpError& e) {
            outcome.wall_s = elapsed_s();
            progress.finish(sim_->step_count(), samplers_->last_e_kin());
            blow_up(e, outcome);
        }
    };
    while (sim_->step_count() < last && !stop_requested()) {
        // To the next step at which anything is due, in one call (the engine fuses the
        // steps in between), at most kMaxStretch steps (progress), ended early by a stop
        // signal or a runaway grain.
        const std::int64_t now = sim_->step_count();
        const std::int64_t hook = test_signal::pending_step().value_or(0);
        const std::int64_t due = std::min(
            {last, now + kMaxStretch, samplers_->next_due(now), trajectories_->next_due(now),
             next_multiple(now, snap_every), next_multiple(now, ckpt_every),
             next_multiple(now, HealthCheck::kCheckEvery), hook > now ? hook : kNeverDue});
        sim_->advance(due - now, stop_requested);
        const std::int64_t s = sim_->step_count();
        const bool checked = s % HealthCheck::kCheckEvery == 0 || writes_more_than_rows(s) ||
                             s == last || stop_requested() || sim_->ran_away();
        if (checked) check();
        record();
        if (ckpt_every > 0 && s % ckpt_every == 0 && s < last) write_checkpoint_now();
        if (checked) {
            samplers_->mark();
            last_good_step_ = s;
        }
        progress.update(s, samplers_->last_e_kin());
        test_signal::at(test_signal::Point::Step, s);
    }
    if (last_good_step_ != sim_->step_count()) {
        // A stop signal came after the last look at the state: the checkpoint and
        // final.csv to come are of a checked state all the same.
        check();
        samplers_->mark();
        last_good_step_ = sim_->step_count();
    }
    outcome.complete = sim_->step_count() >= last;
    if (const int sig = pending_stop_signal(); sig != 0 && !outcome.complete) {
        outcome.exit_code = 128 + sig;
    }
    outcome.wall_s = elapsed_s();
    outcome.last_step = sim_->step_count();
    progress.finish(outcome.last_step, samplers_->last_e_kin());
    return outcome;
}

void RunInProgress::finish_outputs() {
    write_checkpoint_now();
    samplers_->finish();
    trajectories_->finish();
    write_state_csv(dir_ / run_files::kFinal,
                    particles_to_table(sim_->particles(), sim_->params().length_m));
    write_final_lammps_data(dir_ / run_files::kFinalData, *sim_, config_);
}

void RunInProgress::blow_up(const BlowUpError& e, RunOutcome& outcome) {
    // The outputs end at the last healthy state: rows since then are dropped, frames and
    // snapshots were written of checked states only, and checkpoint.bin keeps the last
    // one written (also of a checked state). No final.csv or final.data: the state is not one to
    // continue from.
    samplers_->rollback();
    samplers_->finish();
    trajectories_->finish();
    outcome.last_step = last_good_step_;
    Ending ending;
    ending.status = "blew_up";
    ending.blow_up = e.what();
    write_summary_now(outcome, ending);
    throw BlowUpError(fmt::format(
        "{} (the outputs in {} end at step {}, the last healthy state; checkpoint.bin holds "
        "step {})",
        e.what(), dir_.string(), last_good_step_, checkpoint_step_));
}

}  // namespace

RunOutcome execute_run(const RunRequest& request) {
    install_stop_handlers();  // idempotent; the CLI installs them before the directory exists
    const fs::path& dir = request.directory;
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
    RunOutcome outcome = run->run(request.quiet);
    const Config& config = run->config();
    run->finish_outputs();
    if (outcome.exit_code != 0) return outcome;  // no summary.json: the run is incomplete

    // The run is complete. A stop signal now ends the analysis and figures cleanly: the
    // summary says which were not made, and the exit status says the command was
    // interrupted.
    test_signal::at(test_signal::Point::PostRun);
    auto stop_requested = [] { return pending_stop_signal() != 0; };
    Ending ending;
    ending.post_run = post_run(dir, request.figures && config.output.figures, request.analysis,
                               request.quiet, config.output.figure_format, stop_requested);
    if (const int sig = pending_stop_signal(); sig != 0) outcome.exit_code = 128 + sig;
    run->write_summary_now(outcome, ending);
    return outcome;
}

}  // namespace granpipe
