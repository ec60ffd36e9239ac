// Reading an initial state (grains.initial_state) by its file name: `.csv` is a state
// CSV (io/csv_state.hpp), `.dump` or `.lammpstrj` a LAMMPS dump whose last frame is the
// state (io/lammps_dump.hpp), anything else a LAMMPS data file (io/lammps_data.hpp).
// All three read columns by name and keep the file's ids, lines and box for the checks
// of setup/system_builder.hpp, which builds the system.
#pragma once

#include <filesystem>

#include "io/particle_file.hpp"
#include "state/memory_budget.hpp"

namespace granpipe {

/// The state in `path`, refusing (InputError naming the line) more particles than the
/// machine's memory could run.
ParticleFile read_initial_state(const std::filesystem::path& path,
                                const AvailableMemory& memory = available_memory());

}  // namespace granpipe
