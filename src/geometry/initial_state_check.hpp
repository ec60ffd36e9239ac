// An initial state checked as geometry before a run starts from it (docs/config.md,
// "Initial-state files"): every mobile grain inside the pipe, no two particles
// overlapping by more than a small fraction of the smaller radius, radii that fit the
// pipe and lie within a factor kMaxRadiusRatio of each other, positions within reach of
// the pipe, speeds a time step can resolve, masses a double can hold. O(N log N): the
// particles are sorted into cells at least one largest diameter wide, and only
// neighbouring cells are compared.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "core/function_ref.hpp"
#include "state/particle_table.hpp"

namespace granpipe {

/// Largest overlap r_i + r_j - d of two particles, in units of the smaller radius (and
/// of a grain with a flat wall, in units of its radius), that an initial state may have.
/// A granpipe run's own states overlap by about 0.5 % at 1 m/s impacts.
inline constexpr double kMaxInitialOverlapRel = 0.05;
/// Largest ratio of the largest to the smallest radius in a state (wall grains included):
/// the neighbour search bins particles by the largest.
inline constexpr double kMaxRadiusRatio = 25.0;
/// Farthest an x position may lie from the pipe [0, L), in pipe lengths (unwrapped
/// positions from LAMMPS image flags are wrapped; farther, wrapping loses precision).
inline constexpr double kMaxPeriodsFromPipe = 1e6;

/// The pipe a state must fit, from the scenario.
struct PipeShape {
    double length_m;        ///< L, periodic along x
    double width_m;         ///< D: the pipe spans 0 < y < D (the wall centre lines)
    double free_width_m;    ///< the width a grain can occupy (D - 2 R_wall for a rough wall)
    bool flat_walls;        ///< the lines y = 0 and y = D are walls (pipe.wall = "flat")
    double dt_s;            ///< the time step, for the speed bounds
    double density_kg_m3;   ///< grains.density_kg_m3, for rows whose density is 0
    double inertia_factor;  ///< I = factor m r^2
};

/// Throws InputError "<where(k)>: ..." for the first particle (lowest index) that breaks a
/// rule; an overlap names both particles. `where(k)` names particle k (a file and line).
void check_initial_state(std::span<const ParticleRecord> particles, const PipeShape& pipe,
                         FunctionRef<std::string(std::size_t)> where);

}  // namespace granpipe
