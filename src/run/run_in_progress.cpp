#include "run/run_in_progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/csv_state.hpp"
#include "io/initial_state.hpp"
#include "observe/energies.hpp"
#include "run/checkpoint.hpp"
#include "run/final_lammps_data.hpp"
#include "run/provenance.hpp"
#include "run/run_files.hpp"
#include "run/schedule.hpp"
#include "run/signals.hpp"
#include "run/summary_json.hpp"
#include "run/test_signal.hpp"
#include "scenario/config_writer.hpp"
#include "setup/system_builder.hpp"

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

const auto stop_requested = [] { return pending_stop_signal() != 0; };

/// How a run ended, for summary.json.
struct Ending {
    std::string status = "complete";  // "complete" or "blew_up"
    PostRunResult post_run;
    std::string blow_up;  // the message, when it blew up
};

void write_summary_of(const fs::path& dir, const Config& config, const RunIdentity& identity,
                      const Simulation& sim, const RunOutcome& outcome, const Ending& ending) {
    const double steps = static_cast<double>(outcome.last_step - outcome.first_step);
    const double rate = outcome.wall_s > 0.0 ? steps / outcome.wall_s : 0.0;
    const Particles& p = sim.particles();
    RunSummary s;
    s.granpipe_version = GRANPIPE_VERSION;
    s.run_id = identity.run_id;
    s.status = ending.status;
    s.scenario = config.scenario.name;
    s.seed = config.scenario.seed;
    s.steps = outcome.last_step;
    s.planned_steps = config.scenario.steps;
    s.started_from_step = outcome.first_step;
    s.time_s = static_cast<double>(outcome.last_step) * config.integration.dt_s;
    s.grains = p.n_grains;
    s.wall_grains = p.n_walls;
    s.integrator = config.integration.integrator == IntegratorKind::Gear ? "gear" : "verlet";
    s.dt_s = config.integration.dt_s;
    s.wall_time_s = outcome.wall_s;
    s.steps_per_s = rate;
    s.grain_steps_per_s = rate * static_cast<double>(p.n_grains);
    s.neighbor_rebuilds = sim.neighbors().rebuilds();
    s.total_grain_mass_kg = total_grain_mass(p);
    if (ending.status == "blew_up") {
        s.blow_up = ending.blow_up;
    } else {
        const Energies e = compute_energies(p);
        s.final_e_kin_J = e.kinetic;
        s.final_e_rot_J = e.rotational;
        s.analysis = ending.post_run.analysis;
        s.figures = ending.post_run.figures;
    }
    s.provenance = provenance_of_run(outcome.started_at);
    write_run_summary(dir, s);
}

}  // namespace

RunInProgress::RunInProgress(const fs::path& dir, const Config& config, InitialState prepare)
    : dir_(dir), config_(config) {
    identity_ = new_run_identity(config_);
    write_run_identity(dir_, identity_);
    sim_.emplace(start_simulation(config_));
    if (prepare) prepare(*sim_);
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

RunInProgress::RunInProgress(const fs::path& dir, ResumePlan plan)
    : dir_(dir), config_(plan.config), identity_(plan.identity) {
    sim_.emplace(std::move(*plan.simulation));
    health_.emplace(config_, plan.checkpoint.reference);
    checkpoint_step_ = plan.checkpoint.step;
    trajectories_.emplace(dir_, config_, plan.checkpoint.step, std::move(plan.trajectories));
    fs::remove(dir_ / run_files::kSummary);
    write_config();
    samplers_.emplace(config_, std::move(plan.tables));
}

std::int64_t RunInProgress::last_step() const {
    return std::max(config_.scenario.steps, outcome_.first_step);
}

void RunInProgress::write_config() {
    config_toml_ = to_toml(config_);
    write_file_atomically(dir_ / run_files::kConfig, config_toml_);
}

/// The rows, frames and snapshot due at the current step.
void RunInProgress::record() {
    samplers_->sample(*sim_);
    trajectories_->record(*sim_);
    const std::int64_t snap_every = config_.output.snapshot_every;
    if (snap_every > 0 && sim_->step_count() % snap_every == 0) write_snapshot(dir_, *sim_);
}

void RunInProgress::write_checkpoint_now() {
    samplers_->flush();  // every row up to the checkpoint is on disk before it
    trajectories_->flush();
    write_checkpoint(
        dir_ / run_files::kCheckpoint,
        capture_checkpoint(*sim_, config_toml_, identity_.run_id, health_->reference()));
    checkpoint_step_ = sim_->step_count();
}

/// Whether anything but table rows falls due at `step` (these are written only of checked
/// states; rows written since the last check are dropped after a blow-up).
bool RunInProgress::writes_more_than_rows(std::int64_t step) const {
    const auto& o = config_.output;
    auto due = [&](std::int64_t every) { return every > 0 && step % every == 0; };
    return due(o.snapshot_every) || due(o.trajectory_every) || due(o.checkpoint_every);
}

void RunInProgress::start(bool quiet) {
    outcome_ = RunOutcome{};
    outcome_.config = config_;
    outcome_.first_step = sim_->step_count();
    last_good_step_ = outcome_.first_step;
    sim_->watch_runaway(health_->runaway_displacement_m());
    progress_.emplace(outcome_.first_step, last_step(), quiet);
    outcome_.started_at = std::chrono::system_clock::now();
    start_ = std::chrono::steady_clock::now();
}

/// A healthy state: the rows so far are good. Else the run ends here (blow_up).
void RunInProgress::check() {
    try {
        health_->check(*sim_);
    } catch (const BlowUpError& e) {
        outcome_.wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        progress_->finish(sim_->step_count(), samplers_->last_e_kin());
        blow_up(e);
    }
}

void RunInProgress::advance_to(std::int64_t step) {
    const std::int64_t last = std::min(step, last_step());
    const std::int64_t ckpt_every = config_.output.checkpoint_every;
    const std::int64_t snap_every = config_.output.snapshot_every;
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
                             s == last_step() || stop_requested() || sim_->ran_away();
        if (checked) check();
        record();
        if (ckpt_every > 0 && s % ckpt_every == 0 && s < last_step()) write_checkpoint_now();
        if (checked) {
            samplers_->mark();
            last_good_step_ = s;
        }
        progress_->update(s, samplers_->last_e_kin());
        test_signal::at(test_signal::Point::Step, s);
    }
}

RunOutcome RunInProgress::finish_stepping() {
    if (last_good_step_ != sim_->step_count()) {
        // A stop signal came after the last look at the state: the checkpoint and
        // final.csv to come are of a checked state all the same.
        check();
        samplers_->mark();
        last_good_step_ = sim_->step_count();
    }
    outcome_.complete = sim_->step_count() >= last_step();
    if (const int sig = pending_stop_signal(); sig != 0 && !outcome_.complete) {
        outcome_.exit_code = 128 + sig;
    }
    outcome_.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    outcome_.last_step = sim_->step_count();
    progress_->finish(outcome_.last_step, samplers_->last_e_kin());
    return outcome_;
}

RunOutcome RunInProgress::run(bool quiet) {
    start(quiet);
    advance_to(last_step());
    return finish_stepping();
}

void RunInProgress::finish_outputs() {
    write_checkpoint_now();
    samplers_->finish();
    trajectories_->finish();
    write_state_csv(dir_ / run_files::kFinal,
                    particles_to_table(sim_->particles(), sim_->params().length_m));
    write_final_lammps_data(dir_ / run_files::kFinalData, *sim_, config_);
}

void RunInProgress::write_summary(const RunOutcome& outcome) {
    Ending ending;
    ending.post_run = outcome.post_run;
    write_summary_of(dir_, config_, identity_, *sim_, outcome, ending);
}

void RunInProgress::blow_up(const BlowUpError& e) {
    // The outputs end at the last healthy state: rows since then are dropped, frames and
    // snapshots were written of checked states only, and checkpoint.bin keeps the last
    // one written (also of a checked state). No final.csv or final.data: the state is not
    // one to continue from.
    samplers_->rollback();
    samplers_->finish();
    trajectories_->finish();
    outcome_.last_step = last_good_step_;
    Ending ending;
    ending.status = "blew_up";
    ending.blow_up = e.what();
    write_summary_of(dir_, config_, identity_, *sim_, outcome_, ending);
    throw BlowUpError(fmt::format(
        "{} (the outputs in {} end at step {}, the last healthy state; checkpoint.bin holds "
        "step {})",
        e.what(), dir_.string(), last_good_step_, checkpoint_step_));
}

}  // namespace granpipe
