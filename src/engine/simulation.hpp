// The step loop. A Simulation owns the particle store, the neighbour lists, the integrator
// and the force field, and advances them with one of two steppers built from those pieces:
//   - the plain step (engine/plain_stepper.hpp): predict, update the neighbour lists,
//     compute the forces, correct; for systems of one slab, whose store stays in cache;
//   - the wavefront stepper (engine/wavefront_stepper.hpp): the same bits, slab by slab
//     and, in large systems, several steps at a time; for systems of two slabs or more.
// One rule picks the stepper at each call of advance (simulation.cpp, use_wavefront);
// either gives the same bits, so the choice is speed only.
// Observation, output and scheduling live outside (run/run_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/function_ref.hpp"
#include "engine/force_field.hpp"
#include "engine/plain_stepper.hpp"
#include "engine/step_probe.hpp"
#include "engine/wavefront_stepper.hpp"
#include "integrate/integrator.hpp"
#include "integrate/integrator_kind.hpp"
#include "neighbor/neighbor_list.hpp"
#include "state/particles.hpp"

namespace granpipe {

/// Which stepper advance() runs: the one the rule picks, or always one of them (tests: the
/// plain stepper is the wavefront stepper's oracle).
enum class StepperChoice { ByRule, Plain, Wavefront };

struct SimulationParams {
    double dt_s = 1e-5;
    double length_m = 6.66;  ///< periodic length L
    double skin_m = 0.002;   ///< Verlet skin
    IntegratorKind integrator = IntegratorKind::Gear;
    ForceFieldParams forces;
    /// Grains per slab of the force sum (neighbor/slab_partition.hpp). It fixes the order
    /// of the sums, so it is part of the system, never chosen from the thread count.
    std::size_t grains_per_slab = kGrainsPerSlab;
    WavefrontParams wavefront;  ///< speed only: any value gives the same bits
    StepperChoice stepper = StepperChoice::ByRule;
};

class Simulation {
  public:
    /// Takes the particles (grains and walls, no ghosts), builds lists, evaluates the
    /// initial forces and primes the integrator.
    Simulation(Particles particles, const SimulationParams& params);

    /// Runs `steps` steps; the store then holds the corrected state at step_count().
    /// One call of n steps is faster than n calls of one, and gives the same bits. stop,
    /// when given, is asked before each step run on its own and before each wavefront
    /// block (at most block_steps steps); once it answers true, the next step is the
    /// call's last (a stop signal ends a long call within a block).
    /// A step whose positions ran away (watch_runaway) is the call's last too.
    void advance(std::int64_t steps, const FunctionRef<bool()>& stop = {});

    /// Watches for a grain running away (a blow-up): ran_away() is true once a step's
    /// positions are more than `displacement_m` from where they were at the last list
    /// rebuild (0: off). That step rebuilds no lists and ends the call of advance().
    void watch_runaway(double displacement_m) {
        runaway_.limit_d2 = displacement_m * displacement_m;
    }
    bool ran_away() const { return runaway_.seen; }

    std::int64_t step_count() const { return step_; }
    double time_s() const { return static_cast<double>(step_) * params_.dt_s; }
    const Particles& particles() const { return particles_; }
    const NeighborList& neighbors() const { return neighbors_; }
    const SimulationParams& params() const { return params_; }
    /// What the wavefront stepper did so far (nothing for a system the plain step runs).
    const SweepStats& sweep_stats() const { return wavefront_.stats(); }
    /// From now on, the wall-clock time of advance() is split into `probe` (nullptr:
    /// detached; no clock is read then). The probe must outlive its attachment.
    void attach_probe(StepProbe* probe);

    /// Restart support: `put_back` writes a saved state into the store (the same particles
    /// as this simulation's), which is then at step `step`, with the neighbour lists
    /// rebuilt from the saved reference positions.
    void restore(const FunctionRef<void(Particles&)>& put_back, std::int64_t step,
                 const std::vector<double>& x_ref, const std::vector<double>& y_ref,
                 std::int64_t rebuilds);
    /// Lets `change` write to the store between steps (tests: a kick, a grain moved); the
    /// motion goes on from there with the lists kept (the next step finds whether they
    /// are stale). Walls and the grain count stay as they are (reinitialise for those).
    void edit(const FunctionRef<void(Particles&)>& change);
    /// Lets `edit` change the store (positions, velocities, walls; tests, twin runs),
    /// then rebuilds the lists and re-evaluates the forces; the motion history restarts
    /// from the new forces.
    void reinitialise(const FunctionRef<void(Particles&)>& edit = {});

  private:
    StepParts parts();

    Particles particles_;
    SimulationParams params_;
    NeighborList neighbors_;
    std::unique_ptr<Integrator> integrator_;
    std::int64_t step_ = 0;
    RunawayWatch runaway_;
    PlainStepper plain_;
    WavefrontStepper wavefront_;
    StepProbe* probe_ = nullptr;
};

}  // namespace granpipe
