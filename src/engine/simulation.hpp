// The step loop. A Simulation owns the particle store, the neighbour lists and the
// integrator, and advances them:
//   predict -> update neighbours (and ghosts) -> compute forces -> correct.
// The predictor and the corrector run slab by slab inside the force sum, on the motion
// history in place, so that each step streams a grain's history through memory once:
//   - inside advance(n), each slab's corrector and the next step's predictor are one
//     pass, run as soon as the slab's forces are final;
//   - the first step of advance(n) predicts each slab just before the first contacts
//     that read it, the last one corrects only, so that between calls the store holds
//     the corrected state, for observers.
// The corrector bounds each grain's next position (forecast when it does not predict) for
// the next step's staleness test (neighbor/displacement_bounds.hpp), decided before
// anything is predicted; a step that needs a rebuild predicts every grain first, then
// rebuilds, then sums. The bits are those of the plain loop (predict all, update, forces,
// correct all) however the steps are grouped into calls (tests/physics/step_sweep_test).
//
// Large systems run several steps at a time as a wavefront over the slabs
// (engine/wavefront.hpp): a block of up to block_steps steps reuses each slab's state
// while it is in cache. Its steps must not need a list rebuild, which only the whole
// block's positions tell: a block is run when the lists are forecast to hold for all of
// its steps (neighbor/stale_forecast.hpp). The motion is saved as a block goes, at the
// start of every few blocks in a row, and if a step of a block would have rebuilt after
// all, the motion is put back and the steps since the save rerun one by one. A block may
// open a call (predicting each slab just before the first contacts that read it) and
// close it (its last step corrects only). The bits are those of the plain loop either way.
// Observation, output and scheduling live outside (run/run_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/function_ref.hpp"
#include "engine/force_field.hpp"
#include "engine/share_balancer.hpp"
#include "integrate/integrator.hpp"
#include "neighbor/neighbor_list.hpp"
#include "neighbor/stale_forecast.hpp"
#include "scenario/config.hpp"
#include "state/motion_snapshot.hpp"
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
    /// Most steps of a wavefront block (1: every step on its own). Speed only: any value
    /// gives the same bits.
    std::size_t block_steps = 16;
    /// Block only when the lists are forecast to hold for the whole block (true), or
    /// always (false: tests, to exercise the fallback at every rebuild).
    bool forecast_blocks = true;
    /// Share the ring among the threads by their measured speeds (true), or in equal
    /// parts (false: a schedule that does not depend on timing, for tests that count
    /// blocks and fallbacks). Speed only: either gives the same bits.
    bool balance_shares = true;
};

/// What the wavefront did so far (Simulation::sweep_stats).
struct SweepStats {
    std::int64_t blocks = 0;         ///< blocks run to the end (a fallback may rerun some)
    std::int64_t blocked_steps = 0;  ///< steps inside those blocks
    std::int64_t rolled_back = 0;    ///< fallbacks: a block needed a rebuild inside
    std::int64_t rerun_steps = 0;    ///< steps rerun one by one in those fallbacks
    // Where the wall-clock time of advance() went, in seconds (the bench's time split):
    double block_s = 0.0;    ///< in blocks (fallback reruns included), rebuilds excluded
    double single_s = 0.0;   ///< in steps run on their own, rebuilds excluded
    double rebuild_s = 0.0;  ///< in list rebuilds (NeighborList::rebuild)
};

class Simulation {
  public:
    /// Takes the particles (grains and walls, no ghosts), builds lists, evaluates the
    /// initial forces and primes the integrator.
    Simulation(Particles particles, const SimulationParams& params);

    /// Runs `steps` steps; the store then holds the corrected state at step_count().
    /// One call of n steps is faster than n calls of one (see the file comment), and
    /// gives the same bits. stop, when given, is asked before each step run on its own
    /// and before each wavefront block (at most block_steps steps); once it answers true,
    /// the next step is the call's last (a stop signal ends a long call within a block).
    /// The call also ends early, the same way, once ran_away().
    void advance(std::int64_t steps, const FunctionRef<bool()>& stop = {});

    /// Watches for a grain running away (a blow-up): ran_away() is true once a grain's next
    /// position is more than `displacement_m` from where it was at the last list rebuild
    /// (the bound the corrector computes anyway; 0: off). The lists are then no longer
    /// rebuilt, and the call of advance() ends.
    void watch_runaway(double displacement_m) { runaway_d2_ = displacement_m * displacement_m; }
    bool ran_away() const {
        return runaway_d2_ > 0.0 && moves_known_ && moves_.max_d2 > runaway_d2_;
    }
    void step() { advance(1); }
    void run(std::int64_t steps) { advance(steps); }

    std::int64_t step_count() const { return step_; }
    double time_s() const { return static_cast<double>(step_) * params_.dt_s; }
    const Particles& particles() const { return particles_; }
    const NeighborList& neighbors() const { return neighbors_; }
    const SimulationParams& params() const { return params_; }
    const SweepStats& sweep_stats() const { return stats_; }

    /// Restart support: put back a saved state (same particle count) at a saved step,
    /// with the neighbour lists rebuilt from the saved reference positions.
    /// Every call drops the forecast of the next positions, so edits made through the
    /// returned reference before the next step() are seen by it; to edit again after a
    /// step, call mutable_particles() again (do not keep the reference across steps for
    /// editing).
    Particles& mutable_particles() {
        moves_known_ = false;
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

    void step_once(bool last);
    /// The neighbour lists for the predicted positions: rebuilt when stale, but not when a
    /// grain ran away (ran_away()).
    void update_lists();
    /// Steps the next wavefront block may take, at most `room` and not room - 1 when it can be
    /// shorter (the call's last step is not left on its own) (0: no block; a block may
    /// be as short as 2 steps before a rebuild, in a system wide enough for kMinBlockSteps). When
    /// this step needs a rebuild, it rebuilds (the block, or the plain step then taken, starts from
    /// the new lists).
    std::size_t block_levels(std::int64_t room);
    /// Runs `levels` steps as one wavefront block, or step by step if one needs a rebuild.
    /// The block opens the call when the store holds the corrected state (it predicts
    /// slab by slab first) and closes it when closes_call (its last step corrects only).
    void step_block(std::size_t levels, bool closes_call);

    std::unique_ptr<Integrator> integrator_;
    std::int64_t step_ = 0;
    bool predicted_ = false;    // inside advance(): the store holds the next prediction
    bool moves_known_ = false;  // moves_ bounds the displacements of the next prediction
    DisplacementBounds moves_;
    std::vector<DisplacementBounds> slab_moves_;  // per slab, merged into moves_
    double runaway_d2_ = 0.0;                     // watch_runaway(), squared (m^2)
    bool wall_forces_zero_ = false;  // wall entries of fx, fy, torque are zero (force_field)
    // The wavefront blocks.
    StaleForecast forecast_;
    ShareBalancer balancer_;  // the ring's shares among the threads (first slab of each tile pair)
    std::vector<DisplacementBounds> level_moves_;  // per level and slab of a block
    // The motion at the start of a block, taken once every kBlocksPerSnapshot blocks in
    // a row (a fallback reruns from there): valid while nothing but blocks ran since.
    // A rebuild invalidates it, so in a flowing pipe (a rebuild every 5 or so blocks) it
    // is taken once per rebuild interval; the bound caps a fallback's rerun when the
    // lists hold for long (at most 16 blocks of 16 steps, run again one by one).
    static constexpr int kBlocksPerSnapshot = 16;
    static constexpr std::int64_t kMinBlockSteps = 4;
    MotionSnapshot snapshot_;
    bool snapshot_valid_ = false;
    int blocks_since_snapshot_ = 0;
    std::int64_t snapshot_step_ = 0;
    DisplacementBounds snapshot_moves_;
    SweepStats stats_;
};

}  // namespace granpipe
