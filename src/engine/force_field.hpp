// Everything that pushes on the grains in one step: gravity, grain-grain contacts,
// grain-wall-grain contacts, flat walls. Evaluated from the current (predicted) state.
#pragma once

#include <cstddef>
#include <vector>

#include "neighbor/neighbor_list.hpp"
#include "physics/contact_law.hpp"
#include "state/particles.hpp"

namespace granpipe {

struct ForceFieldParams {
    ContactLaw law;
    double gravity_x = 9.81;         ///< m/s^2, along the pipe axis (docs/model.md: +x)
    double gravity_y = 0.0;          ///< m/s^2, across (0 in the pipe; tests use it)
    bool wall_mass_infinite = true;  ///< grain-wall m_eff = m_grain (docs/model.md default)
    bool flat_walls = false;         ///< walls are the lines y = flat_wall_lo, y = flat_wall_hi
    double flat_wall_lo = 0.0;       ///< m
    double flat_wall_hi = 0.05;      ///< m
};

/// Fills fx, fy, torque of every owned grain (ghost forces are folded in) and of the grain
/// ghosts. Wall grains and their images take no force: their entries are never written
/// (NeighborList::setup_walls sets them to zero; they are two thirds of the particles of a
/// rough pipe, and zeroing them every step cost more than the gravity).
/// Summed slab by slab (neighbor/slab_partition.hpp), in parallel (OpenMP) for large
/// systems; the result is bit-identical for any thread count, and to
/// compute_forces_reference when the system is a single slab.
void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params);

/// The contributions of a slab's pairs to the front grains of the next slab (one set per
/// calling thread, shared by its OpenMP team; capacity reused from call to call).
struct CrossSums {
    std::vector<double> fx, fy, torque;
};

/// compute_forces in its two parts per slab, for a sweep that orders them itself
/// (engine/wavefront_stepper.hpp; compute_forces uses it too):
///   contacts(s): starts slab s's grains at their weight and adds all of slab s's pairs
///     (its own grains directly, the next slab's front grains into cross slots, the
///     ghosts for the last slab; it zeroes those slots first). It reads the positions
///     and velocities of slab s, of the next slab's front grains (the last slab: of the
///     ghosts) and of the wall grains.
///   complete(s): adds slab s's cross slots (slab 0: the ghosts' totals). It needs
///     contacts(s - 1) and contacts(s) (slab 0: contacts(S - 1) and contacts(0)) of the
///     same step; slab s's forces are then final.
/// The sum's bits depend on nothing but that every complete(s) follows the two
/// contacts it needs, and every contacts(s) of the next step follows this step's
/// complete(s) (its cross slots and forces are overwritten).
class SlabForceSum {
  public:
    SlabForceSum(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params);
    void contacts(std::size_t s) const;
    void complete(std::size_t s) const;

  private:
    Particles& p_;
    const NeighborList& neighbors_;
    const ForceFieldParams& params_;
    CrossSums& cross_;
};

/// The plain serial loops (scatter into both partners of a pair, in list order): the
/// oracle of compute_forces in tests and microbenchmarks. Equal to compute_forces to the
/// last bit for one slab, to round-off for several (another order of the same sums).
void compute_forces_reference(Particles& p, const NeighborList& neighbors,
                              const ForceFieldParams& params);

}  // namespace granpipe
