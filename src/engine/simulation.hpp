// The step loop. A Simulation owns the particle store, the neighbour lists and the
// integrator, and advances them one step at a time:
//   predict -> update neighbours (and ghosts) -> compute forces -> correct.
// With an integrator that stages its prediction (Gear), the corrector of one step and the
// predictor of the next run as one pass over the motion history (half the memory
// traffic), the prediction going to staged_ arrays that are swapped into the store at the
// start of the next step:
//   [predict into staged_, first step only] -> swap staged_ in -> update neighbours ->
//   compute forces -> correct, and predict the next step into staged_.
// Either way, after step() the store holds the corrected state at step_count(), and the
// bits are those of the plain loop. Observation, output and scheduling live outside
// (run/run_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>

#include "engine/force_field.hpp"
#include "integrate/integrator.hpp"
#include "neighbor/neighbor_list.hpp"
#include "scenario/config.hpp"
#include "state/particles.hpp"

namespace granpipe {

struct SimulationParams {
    double dt_s = 1e-5;
    double length_m = 6.66;  ///< periodic length L
    double skin_m = 0.002;   ///< Verlet skin
    IntegratorKind integrator = IntegratorKind::Gear;
    ForceFieldParams forces;
    /// Grains per slab of the force sum (neighbor/slab_partition.hpp). It fixes the order
    /// of the sums, so it is part of the system, never chosen from the thread count.
    std::size_t grains_per_slab = kGrainsPerSlab;
};

class Simulation {
  public:
    /// Takes the particles (grains and walls, no ghosts), builds lists, evaluates the
    /// initial forces and primes the integrator.
    Simulation(Particles particles, const SimulationParams& params);

    void step();
    void run(std::int64_t steps) {
        for (std::int64_t s = 0; s < steps; ++s) step();
    }

    std::int64_t step_count() const { return step_; }
    double time_s() const { return static_cast<double>(step_) * params_.dt_s; }
    const Particles& particles() const { return particles_; }
    const NeighborList& neighbors() const { return neighbors_; }
    const SimulationParams& params() const { return params_; }

    /// Restart support: put back a saved state (same particle count) at a saved step,
    /// with the neighbour lists rebuilt from the saved reference positions.
    /// Every call drops the staged prediction, so edits made through the returned
    /// reference before the next step() are seen by it; to edit again after a step, call
    /// mutable_particles() again (do not keep the reference across steps for editing).
    Particles& mutable_particles() {
        staged_valid_ = false;
        wall_forces_zero_ = false;
        return particles_;
    }
    void restore(std::int64_t step, const std::vector<double>& x_ref,
                 const std::vector<double>& y_ref, std::int64_t rebuilds);
    /// After editing positions or velocities by hand (tests, twin runs): rebuild lists
    /// and re-evaluate forces; the motion history restarts from the new forces.
    void reinitialise();

  private:
    Particles particles_;
    SimulationParams params_;
    NeighborList neighbors_;
    void stage_prediction();

    std::unique_ptr<Integrator> integrator_;
    std::int64_t step_ = 0;
    StagedMotion staged_;  // next step's predicted x, y, vx, vy, omega (fused Gear)
    std::vector<double> reorder_scratch_;
    bool staged_valid_ = false;  // staged_ holds the prediction from the current store
    bool moves_known_ = false;   // moves_ bounds the displacements of staged_ (the sweep)
    DisplacementBounds moves_;
    std::vector<DisplacementBounds> slab_moves_;  // per slab, merged into moves_
    bool wall_forces_zero_ = false;  // wall entries of fx, fy, torque are zero (force_field)
};

}  // namespace granpipe
