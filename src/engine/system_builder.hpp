// Turns a resolved Config (and optionally an initial-state table) into the particle
// store and the parameters of a run: walls, grains, masses, inertia, initial velocities.
// Random draws, in a fixed order, all from one generator seeded by scenario.seed:
// wall row(s), radii, then per grain v_y and omega.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/memory_budget.hpp"
#include "engine/simulation.hpp"
#include "geometry/grain_placement.hpp"
#include "io/particle_table.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// The channel the generated grains are packed into (geometry/grain_placement.hpp):
/// between the wall grains' inner surfaces (rough), or the wall lines.
Channel initial_channel(const Config& config);

/// Most wall grains the scenario's rough wall can have (both rows; 0 for other walls).
std::uint64_t expected_wall_grains(const Config& config);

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
/// against `memory` (engine/memory_budget.hpp), and for a state file (`file`, read by
/// io/initial_state.hpp) the box against pipe.length_m and every particle as geometry
/// (geometry/initial_state_check.hpp). The file's wall grains are the wall; a file
/// without wall grains gets the scenario's wall (pipe.wall: the rough rows drawn from
/// scenario.seed as for a generated state, the flat lines, or none). The file's ids
/// (if any) give the grains' identities, by rank. Throws InputError naming the file
/// and line, or the key.
BuiltSystem build_system(const Config& config, const ParticleFile* file = nullptr,
                         const AvailableMemory& memory = available_memory());

/// The Simulation of a built system.
Simulation make_simulation(BuiltSystem&& built);

}  // namespace granpipe
