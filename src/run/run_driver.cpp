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
#include "run/post_run.hpp"
#include "run/progress.hpp"
#include "run/run_files.hpp"
#include "run/samplers.hpp"
#include "run/schedule.hpp"
#include "run/signals.hpp"
#include "run/trajectories.hpp"
#include "scenario/config_loader.hpp"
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

void write_summary(const fs::path& dir, const Config& config, const Simulation& sim,
                   const RunOutcome& outcome) {
    const double steps = static_cast<double>(outcome.last_step - outcome.first_step);
    const double rate = outcome.wall_s > 0.0 ? steps / outcome.wall_s : 0.0;
    const Particles& p = sim.particles();
    nlohmann::json j;
    j["granpipe_version"] = GRANPIPE_VERSION;
    j["scenario"] = config.scenario.name;
    j["seed"] = config.scenario.seed;
    j["steps"] = outcome.last_step;
    j["planned_steps"] = config.scenario.steps;
    j["started_from_step"] = outcome.first_step;
    j["time_s"] = sim.time_s();
    j["grains"] = p.n_grains;
    j["wall_grains"] = p.n_walls;
    j["integrator"] = config.integration.integrator == IntegratorKind::Gear ? "gear" : "verlet";
    j["dt_s"] = config.integration.dt_s;
    j["wall_time_s"] = outcome.wall_s;
    j["steps_per_s"] = rate;
    j["grain_steps_per_s"] = rate * static_cast<double>(p.n_grains);
    j["neighbor_rebuilds"] = sim.neighbors().rebuilds();
    j["total_grain_mass_kg"] = total_grain_mass(p);
    const Energies e = compute_energies(p);
    j["final_e_kin_J"] = e.kinetic;
    j["final_e_rot_J"] = e.rotational;
    write_file_atomically(dir / run_files::kSummary, j.dump(2) + "\n");
}

}  // namespace

RunOutcome execute_run(const RunRequest& request) {
    const fs::path& dir = request.directory;
    Config config = request.config;
    std::optional<std::int64_t> resume_step;
    std::optional<Simulation> sim;
    if (request.resume) {
        const Checkpoint ckpt = read_checkpoint(dir / run_files::kCheckpoint);
        config = load_config_string(ckpt.config_toml, (dir / run_files::kCheckpoint).string());
        sim.emplace(restore_simulation(ckpt, simulation_params(config)));
        resume_step = ckpt.step;
        fs::remove(dir / run_files::kSummary);  // the run is incomplete again
    } else {
        sim.emplace(start_simulation(config));
    }
    if (request.total_steps) config.scenario.steps = *request.total_steps;
    const std::string config_toml = to_toml(config);
    write_file_atomically(dir / run_files::kConfig, config_toml);

    RunOutcome outcome;
    outcome.config = config;
    outcome.first_step = sim->step_count();
    const std::int64_t last = std::max(config.scenario.steps, outcome.first_step);
    Samplers samplers(dir, config, resume_step);
    Trajectories trajectories(dir, config, resume_step);
    if (!resume_step) {
        samplers.sample(*sim);
        trajectories.record(*sim);
        if (config.output.snapshot_every > 0) write_snapshot(dir, *sim);
    }

    install_stop_handlers();
    Progress progress(outcome.first_step, last, request.quiet);
    const auto start = std::chrono::steady_clock::now();
    auto checkpoint = [&] {
        samplers.flush();
        trajectories.flush();
        write_checkpoint(dir / run_files::kCheckpoint, capture_checkpoint(*sim, config_toml));
    };
    const std::int64_t ckpt_every = config.output.checkpoint_every;
    const std::int64_t snap_every = config.output.snapshot_every;
    auto stop_requested = [] { return pending_stop_signal() != 0; };
    while (sim->step_count() < last) {
        // To the next step at which anything is due, in one call (the engine fuses the
        // steps in between), at most kMaxStretch steps (progress), ended early by a stop
        // signal.
        const std::int64_t now = sim->step_count();
        const std::int64_t due =
            std::min({last, now + kMaxStretch, samplers.next_due(now), trajectories.next_due(now),
                      next_multiple(now, snap_every), next_multiple(now, ckpt_every)});
        sim->advance(due - now, stop_requested);
        const std::int64_t s = sim->step_count();
        samplers.sample(*sim);
        trajectories.record(*sim);
        if (snap_every > 0 && s % snap_every == 0) write_snapshot(dir, *sim);
        if (ckpt_every > 0 && s % ckpt_every == 0 && s < last) checkpoint();
        progress.update(s, samplers.last_e_kin());
        if (const int sig = pending_stop_signal(); sig != 0) {
            outcome.exit_code = 128 + sig;
            break;
        }
    }
    outcome.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.last_step = sim->step_count();
    progress.finish(outcome.last_step, samplers.last_e_kin());

    checkpoint();
    samplers.finish();
    trajectories.finish();
    write_state_csv(dir / run_files::kFinal,
                    particles_to_table(sim->particles(), sim->params().length_m));
    write_final_lammps_data(dir / run_files::kFinalData, *sim, config);
    if (outcome.exit_code != 0) return outcome;  // no summary.json: the run is incomplete
    post_run(dir, request.figures && config.output.figures, request.analysis, request.quiet,
             config.output.figure_format);
    write_summary(dir, config, *sim, outcome);
    return outcome;
}

}  // namespace granpipe
