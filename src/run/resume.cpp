#include "run/resume.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "run/health_check.hpp"
#include "run/run_files.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {

namespace {

namespace fs = std::filesystem;

/// The checkpoint's scenario, through the checks every scenario passes.
Config checked_config(const Checkpoint& ckpt, const fs::path& ckpt_path) {
    Config config = load_config_string(ckpt.config_toml, ckpt_path.string());
    // The initial-state file was read when the run began; a resume does not read it
    // again, so it need not exist any more. Everything else is validated as written.
    Config checked = config;
    checked.grains.initial_state.clear();
    validate(checked);
    if (config.grains.initial_state.empty() &&
        ckpt.particles.n_grains != static_cast<std::size_t>(config.grains.count)) {
        throw InputError(fmt::format("{}: corrupt checkpoint: {} grains, its scenario has {}",
                                     ckpt_path.string(), ckpt.particles.n_grains,
                                     config.grains.count));
    }
    return config;
}

void check_ownership(const fs::path& dir, const fs::path& ckpt_path, const Checkpoint& ckpt,
                     const Config& config, const RunIdentity& identity) {
    const RunIdentity owner{ckpt.run_id, config.scenario.name, config.scenario.seed};
    if (owner.run_id == identity.run_id && owner.scenario == identity.scenario &&
        owner.seed == identity.seed) {
        return;
    }
    throw InputError(fmt::format(
        "{}: the checkpoint belongs to another run: {}, at step {}; {} holds {} (put back "
        "its own checkpoint, or start the other run's own directory)",
        ckpt_path.string(), describe(owner), ckpt.step, dir.string(), describe(identity)));
}

std::int64_t checked_total(const fs::path& dir, std::int64_t done, std::int64_t planned,
                           std::optional<std::int64_t> requested) {
    const bool finished = fs::exists(dir / run_files::kSummary);
    const std::int64_t total = requested.value_or(planned);
    if (total > done || (total == done && !finished)) return total;
    if (requested) {
        throw InputError(fmt::format(
            "--steps {}: the run in {} has done {} steps already; continue it with --steps N, "
            "N > {} (nothing was changed)",
            *requested, dir.string(), done, done));
    }
    throw InputError(
        fmt::format("--resume {}: the run is complete ({} steps); extend it with --steps N, N > {} "
                    "(nothing was changed)",
                    dir.string(), done, done));
}

}  // namespace

ResumePlan prepare_resume(const fs::path& dir, std::optional<std::int64_t> total_steps) {
    const fs::path ckpt_path = dir / run_files::kCheckpoint;
    ResumePlan plan;
    plan.checkpoint = read_checkpoint(ckpt_path);
    plan.config = checked_config(plan.checkpoint, ckpt_path);
    plan.identity = read_run_identity(dir);
    check_ownership(dir, ckpt_path, plan.checkpoint, plan.config, plan.identity);
    plan.config.scenario.steps =
        checked_total(dir, plan.checkpoint.step, plan.config.scenario.steps, total_steps);

    try {
        const HealthCheck health(plan.config, plan.checkpoint.reference);
        health.check_grains(plan.checkpoint.particles, plan.checkpoint.step);  // before lists
        plan.simulation.emplace(
            restore_simulation(plan.checkpoint, simulation_params(plan.config)));
        health.check(*plan.simulation);
    } catch (const BlowUpError& e) {
        throw InputError(fmt::format("{}: the saved state is not one a run can reach: {}",
                                     ckpt_path.string(), e.what()));
    }
    plan.tables = Samplers::prepare_resume(dir, plan.config, plan.checkpoint.step);
    plan.trajectories = Trajectories::prepare_resume(dir, plan.config, plan.checkpoint.step);
    return plan;
}

}  // namespace granpipe
