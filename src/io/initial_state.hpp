// Reading an initial state (grains.initial_state) by its file name: `.csv` is a state
// CSV (io/csv_state.hpp), `.dump` or `.lammpstrj` a LAMMPS dump whose last frame is the
// state (io/lammps_dump.hpp), anything else a LAMMPS data file (io/lammps_data.hpp).
// All three read columns by name and keep the file's ids, lines and box for the checks
// of engine/system_builder.hpp, which builds the system. A run starts with
//
//   BuiltSystem built = build_run_system(config);  // print built.warnings
//   config = built.config;                          // what runs (the file's grain count)
//   Simulation sim = make_simulation(std::move(built));
#pragma once

#include <filesystem>

#include "engine/memory_budget.hpp"
#include "engine/system_builder.hpp"
#include "io/particle_table.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// The state in `path`, refusing (InputError naming the line) more particles than the
/// machine's memory could run.
ParticleFile read_initial_state(const std::filesystem::path& path,
                                const AvailableMemory& memory = available_memory());

/// The system of a run: generated from the Config, or built from the state file
/// config.grains.initial_state; checked as build_system says, before anything large is
/// allocated.
BuiltSystem build_run_system(const Config& config,
                             const AvailableMemory& memory = available_memory());

}  // namespace granpipe
