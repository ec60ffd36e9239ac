// Turns a resolved Config (and optionally an initial-state table) into the particle
// store and the parameters of a run: walls, grains, masses, inertia, initial velocities.
// A run starts with
//
//   BuiltSystem built = build_run_system(config);  // print built.warnings
//   config = built.config;                          // what runs (the file's grain count)
//   Simulation sim = make_simulation(std::move(built));
//
// Random draws, in a fixed order, all from one generator seeded by scenario.seed:
// wall row(s), radii, then per grain v_y and omega.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/particle_file.hpp"
#include "scenario/config.hpp"
#include "scenario/initial_layout.hpp"
#include "state/memory_budget.hpp"

namespace granpipe {

/// Parameters of the run derived from the Config.
SimulationParams simulation_params(const Config& config);
/// The contact law of a scenario's [contact] table (docs/model.md), its histories
/// advancing by dt_s per step; a restitution and contact time resolved (N2).
ContactLaw contact_law(const ContactConfig& contact, double dt_s);

/// The initial particles generated from the Config (walls, placed grains, velocities).
Particles generate_particles(const Config& config);

/// Particles from a table (CSV or LAMMPS input): rows with fixed = true are wall
/// grains. Masses and inertia from the Config's density and inertia shape.
Particles particles_from_table(const Config& config, const ParticleTable& table);

/// The current state as a table (owned grains in identity order, then wall grains),
/// wrapped into [0, L).
ParticleTable particles_to_table(const Particles& p, double length_m);

/// A Simulation ready to step: generated, or from a table (unchecked: tests and benches).
Simulation make_simulation(const Config& config, const ParticleTable* initial = nullptr);

/// A system ready to become a Simulation, and the Config that describes what will run.
struct BuiltSystem {
    Config config;  ///< as given, but grains.count = the file's mobile grains
    Particles particles;
    std::vector<std::string> warnings;  ///< one line each, for the user (stderr)
};

/// The system of a run, checked before anything large is allocated: its estimated memory
/// against `memory` (state/memory_budget.hpp), and for a state file (`file`, read by
/// io/initial_state.hpp) the box against pipe.length_m and every particle as geometry
/// (geometry/initial_state_check.hpp). The file's wall grains are the wall; a file
/// without wall grains gets the scenario's wall (pipe.wall: the rough rows drawn from
/// scenario.seed as for a generated state, the flat lines, or none). The file's ids
/// (if any) give the grains' identities, by rank. Throws InputError naming the file
/// and line, or the key.
BuiltSystem build_system(const Config& config, const ParticleFile* file = nullptr,
                         const AvailableMemory& memory = available_memory());

/// The system of a run: generated from the Config, or built from the state file
/// config.grains.initial_state (read by io/initial_state.hpp); checked as build_system
/// says, before anything large is allocated.
BuiltSystem build_run_system(const Config& config,
                             const AvailableMemory& memory = available_memory());

/// The Simulation of a built system.
Simulation make_simulation(BuiltSystem&& built);

}  // namespace granpipe
