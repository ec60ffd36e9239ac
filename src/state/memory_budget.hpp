// What a system of particles will take in memory, and what the machine has: checked
// before anything of that size is allocated, so that an input asking for too much
// (grains.count = 1e9, a pipe a kilometre long, a state file of 1e8 rows) is a clear
// error (exit 2) with both numbers, not an allocation failure or the kernel's OOM killer.
#pragma once

#include <cstdint>
#include <string>

namespace granpipe {

/// Bytes a run holds per mobile grain, per wall grain, per row of an initial-state table
/// while it is built, and in all (upper bounds measured at 6e4 grains with 1.3e5 and
/// 1.3e6 wall grains: about 870 B per grain and 250 B per wall grain at peak).
inline constexpr std::uint64_t kBytesPerGrain = 1000;
inline constexpr std::uint64_t kBytesPerWallGrain = 300;
inline constexpr std::uint64_t kBytesPerStateRow = 100;
inline constexpr std::uint64_t kBaseBytes = std::uint64_t{16} << 20;

/// Memory the process may still use (bytes), and what limits it: the least of the
/// kernel's MemAvailable (/proc/meminfo), the cgroup's memory.max less memory.current,
/// and the address-space limit (RLIMIT_AS) less what the process has mapped.
struct AvailableMemory {
    std::uint64_t bytes = 0;
    std::string source;  ///< "MemAvailable", "cgroup memory.max" or "RLIMIT_AS"
};
AvailableMemory available_memory();

/// Estimated peak bytes of a run of `grains` mobile and `walls` wall grains, with
/// `state_rows` rows of an initial-state table held while it is built. Saturates at
/// UINT64_MAX instead of overflowing.
std::uint64_t estimated_run_bytes(std::uint64_t grains, std::uint64_t walls,
                                  std::uint64_t state_rows = 0);

/// Throws InputError "<what> needs about <estimate> bytes (<n> grains, <m> wall grains),
/// more than the <available> bytes this machine has available (<source>)" when the
/// estimate exceeds `available`. The particles must also be indexable by 32 bits.
void check_run_memory(const std::string& what, std::uint64_t grains, std::uint64_t walls,
                      std::uint64_t state_rows, const AvailableMemory& available);

/// The most grains of an initial-state file that fit into `available` (counted as mobile
/// grains, each with its table row).
std::uint64_t most_state_rows(const AvailableMemory& available);

/// "2.1 GB": bytes for a message, with the exact number beside it by the caller.
std::string human_bytes(std::uint64_t bytes);

}  // namespace granpipe
