// Everything that pushes on the grains in one step: gravity, grain-grain contacts,
// grain-wall-grain contacts, flat walls. Evaluated from the current (predicted) state.
#pragma once

#include <cstddef>
#include <vector>

#include "core/function_ref.hpp"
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

/// Zeroes and fills fx, fy, torque of every owned grain (ghost forces are folded in) and
/// zeroes those of wall grains and their images. walls_zeroed = true: the caller knows the
/// wall entries are still zero from the last call (nothing writes them), and they are
/// left alone (they are two thirds of the particles of a rough pipe).
/// Summed slab by slab (neighbor/slab_partition.hpp), in parallel (OpenMP) for large
/// systems; the result is bit-identical for any thread count, and to
/// compute_forces_reference when the system is a single slab.
/// The hooks let a step finish grains slab by slab while they are in cache
/// (engine/simulation.cpp). Each, when given, is called once per slab s with its owned
/// grains [begin, end), on the thread that sums the slab:
///   before: ahead of everything in the call that reads the slab's positions or
///     velocities; it may move the slab's grains. Slab 0's call precedes every slab's
///     contacts, so it may also refresh the grain ghosts (only the last slab reads them).
///   done: as soon as the slab's forces are final and nothing else of the call will read
///     its grains; it may change their positions and velocities.
using SlabHook = FunctionRef<void(std::size_t slab, std::size_t begin, std::size_t end)>;
struct SlabHooks {
    SlabHook before;
    SlabHook done;
};
void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params,
                    bool walls_zeroed = false, const SlabHooks& hooks = {});

/// The contributions of a slab's pairs to the front grains of the next slab (one set per
/// calling thread, shared by its OpenMP team; capacity reused from call to call).
struct CrossSums {
    std::vector<double> fx, fy, torque;
};

/// compute_forces in its two parts per slab, for a sweep that orders them itself
/// (engine/wavefront.hpp; compute_forces uses it too):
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
                              const ForceFieldParams& params, bool walls_zeroed = false);

}  // namespace granpipe
