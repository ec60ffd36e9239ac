// When periodic outputs fall due: a run advances the simulation in stretches from one due
// step to the next (run/run_driver.cpp), which lets the engine fuse the steps in between
// (engine/simulation.hpp).
#pragma once

#include <cstdint>
#include <limits>

namespace granpipe {

/// "Never": the next due step of an output that is off.
inline constexpr std::int64_t kNeverDue = std::numeric_limits<std::int64_t>::max();

/// The first step after `step` that is a multiple of `every` (kNeverDue when every <= 0).
inline std::int64_t next_multiple(std::int64_t step, std::int64_t every) {
    if (every <= 0) return kNeverDue;
    const std::int64_t r = step % every;
    return step + (r < 0 ? -r : every - r);
}

}  // namespace granpipe
