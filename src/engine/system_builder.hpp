// Turns a resolved Config (and optionally an initial-state table) into the particle
// store and the parameters of a run: walls, grains, masses, inertia, initial velocities.
// Random draws, in a fixed order, all from one generator seeded by scenario.seed:
// wall row(s), radii, then per grain v_y and omega.
#pragma once

#include "engine/simulation.hpp"
#include "io/particle_table.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// Parameters of the run derived from the Config.
SimulationParams simulation_params(const Config& config);

/// The initial particles generated from the Config (walls, placed grains, velocities).
Particles generate_particles(const Config& config);

/// Particles from a table (CSV or LAMMPS input): rows with fixed = true are wall
/// grains. Masses and inertia from the Config's density and inertia shape.
Particles particles_from_table(const Config& config, const ParticleTable& table);

/// The current state as a table (owned grains in identity order, then wall grains),
/// wrapped into [0, L).
ParticleTable particles_to_table(const Particles& p, double length_m);

/// A Simulation ready to step: generated, or from config.grains.initial_state's table.
Simulation make_simulation(const Config& config, const ParticleTable* initial = nullptr);

}  // namespace granpipe
