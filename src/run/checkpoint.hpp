// Checkpoints: the complete state of a run at one step, enough to continue it bit for
// bit (particle arrays, motion history, neighbour-list reference positions, the
// contacts' history, the resolved scenario). Binary, versioned and self-checking:
//   magic "GRANPIPE" "CKPT" | u32 version | u64 payload bytes | payload | u64 FNV-1a
// Numbers are stored in the machine's native little-endian layout (x86_64, arm64);
// a file from another layout fails the magic/checksum test with a clear message.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/simulation.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// Version 2 adds the contacts' history (docs/model.md, "Contact history"); a version 1
/// file is refused (it cannot say whether its run had one).
inline constexpr std::uint32_t kCheckpointVersion = 2;

struct Checkpoint {
    std::int64_t step = 0;
    std::int64_t rebuilds = 0;
    std::string config_toml;  ///< the resolved scenario of the run
    Particles particles;      ///< owned grains and walls (no ghosts)
    std::vector<double> x_ref, y_ref;
    SavedContacts contacts;  ///< empty for a law without history
};

/// Captures a simulation's state.
Checkpoint capture_checkpoint(const Simulation& sim, std::string config_toml);

/// Writes atomically (temp file, fsync, rename).
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& ckpt);

/// Reads and verifies; throws InputError naming the file and what is wrong (missing,
/// not a checkpoint, other version, truncated, checksum mismatch, a contact naming no
/// grain).
Checkpoint read_checkpoint(const std::filesystem::path& path);

/// A Simulation in exactly the saved state.
Simulation restore_simulation(const Checkpoint& ckpt, const SimulationParams& params);

}  // namespace granpipe
