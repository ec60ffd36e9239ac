// Continuing a run from its checkpoint. Everything a resume needs is read and checked
// before anything in the run directory changes, so a resume that is refused leaves the
// directory as it was (a finished run keeps its summary.json and config.toml).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "engine/simulation.hpp"
#include "run/checkpoint.hpp"
#include "run/run_identity.hpp"
#include "run/samplers.hpp"
#include "run/trajectories.hpp"
#include "scenario/config.hpp"

namespace granpipe {

struct ResumePlan {
    Checkpoint checkpoint;
    Config config;  ///< the checkpoint's scenario, checked, with the new total of steps
    RunIdentity identity;
    std::optional<Simulation> simulation;  ///< the saved state, restored
    SamplerResume tables;
    TrajectoriesResume trajectories;  ///< the H5MD file's frames up to the checkpoint
};

/// Reads and checks, in this order, refusing with InputError (exit 2) at the first
/// problem: the checkpoint (format, checksum, contents); its scenario, by validate() like
/// any scenario; that it is this directory's run (run.json: id, scenario and seed); the
/// steps: `total_steps` (default: the scenario's) must exceed the steps done, or equal
/// them in a run that has not finished (no summary.json), which is then only completed;
/// the saved state's health (run/health_check.hpp); the tables' rows up to the
/// checkpoint's step; the H5MD trajectory's frames up to it. Writes nothing.
ResumePlan prepare_resume(const std::filesystem::path& dir,
                          std::optional<std::int64_t> total_steps);

}  // namespace granpipe
