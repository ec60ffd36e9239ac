// What the three state-file harnesses do with a file that reads: what a run does with it
// (io/initial_state.hpp), in the small pipe of the seeds (L = 0.2 m, the other keys the
// defaults): the box and geometry checks of build_system, then the Simulation, whose
// neighbour lists are where an unchecked number from a file once wrote past an array.
#pragma once

#include "fuzz_support.hpp"
#include "io/particle_file.hpp"
#include "scenario/config.hpp"
#include "setup/system_builder.hpp"

namespace granpipe::fuzz {

/// The pipe length of the seed files (tests/fuzz/corpus: a run of 12 grains, L = 0.2 m).
inline constexpr double kSeedPipeLength_m = 0.2;

/// Builds and starts a run from `file`; InputError if the checks refuse it.
inline void run_from_state(const ParticleFile& file) {
    Config config;
    config.pipe.length_m = kSeedPipeLength_m;
    make_simulation(build_system(config, &file, fuzz_memory()));
}

}  // namespace granpipe::fuzz
