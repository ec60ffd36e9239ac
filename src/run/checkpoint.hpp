// Checkpoints: the complete state of a run at one step, enough to continue it bit for
// bit (particle arrays, motion history, neighbour-list reference positions, the
// resolved scenario, the contacts' history), and whose run it is (the run id of run.json,
// run/run_identity.hpp) with the energy reference its health checks judge by. Binary, versioned and
// self-checking:
//   magic "GRANPIPE" "CKPT" | u32 version | u64 payload bytes | payload | u64 FNV-1a
// payload (version 3): i64 step | i64 rebuilds | text run id | f64 E_0 | f64 sum m X_0 |
//   text scenario TOML | u64 grains | u64 walls | the arrays of visit_arrays (each u64
//   count, then the values) | x_ref | y_ref | the contacts (grain pairs, wall pairs: u64
//   count, then {u32 first, u32 second, f64 s, f64 psi} each; flat walls: u64 count, then
//   {f64 s, f64 psi} each);  text = u64 bytes, then the bytes.
// Numbers are stored in the machine's native little-endian layout (x86_64, arm64);
// a file from another layout fails the magic/checksum test with a clear message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/simulation.hpp"
#include "run/health_check.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// Version 3 adds the contacts' history (docs/model.md, "Contact history"); an older file
/// is refused (it cannot say whether its run had one).
inline constexpr std::uint32_t kCheckpointVersion = 3;

struct Checkpoint {
    std::int64_t step = 0;
    std::int64_t rebuilds = 0;
    std::string run_id;         ///< the run's id (run.json)
    EnergyReference reference;  ///< the run's start, for its health checks
    std::string config_toml;    ///< the resolved scenario of the run
    Particles particles;        ///< owned grains and walls (no ghosts)
    std::vector<double> x_ref, y_ref;
    SavedContacts contacts;  ///< empty for a law without history
};

/// Captures a simulation's state.
Checkpoint capture_checkpoint(const Simulation& sim, std::string config_toml, std::string run_id,
                              const EnergyReference& reference);

/// Writes atomically (temp file, fsync, rename): the previous checkpoint stays in place
/// until the new one is complete on disk.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& ckpt);

/// Reads and verifies; throws InputError naming the file and what is wrong (missing,
/// not a checkpoint, other version, truncated, checksum mismatch, a value no run writes:
/// a non-finite number, a radius or mass <= 0, ids that are not 0 .. grains - 1, a
/// contact naming no grain), and
/// EnvironmentError when the path is a directory.
Checkpoint read_checkpoint(const std::filesystem::path& path);

/// A Simulation in exactly the saved state.
Simulation restore_simulation(const Checkpoint& ckpt, const SimulationParams& params);

}  // namespace granpipe
