// The wavefront stepper: the plain step's bits (engine/plain_stepper.hpp) for systems
// whose store no longer fits in cache, from the same pieces taken slab by slab
// (SlabForceSum, the integrator's range forms, the lists' ghosts and bounds).
//
// The fused sweep, stated once (this file and wavefront_stepper.cpp are the only code
// that knows it). A sweep runs T >= 1 steps over the slab ring as the tasks of
// engine/wavefront.hpp: each step of a slab is its contacts, then its finish (complete
// its sums; correct it and predict its next step in one pass, in place, while it is in
// cache). T = 1 is a single step slab by slab; T > 1 a block, each slab taken through all
// its steps while it is in cache, so that the store streams from memory once per block.
//   - Between calls of advance() the store holds the corrected state, as after a plain
//     step. A sweep that opens a call predicts each slab just before the first contacts
//     that read it; the call's last step corrects only.
//   - The lists must hold for every step of a sweep. The finish bounds each slab's next
//     positions (forecast by the integrator when it does not predict them), so the next
//     step's staleness test is decided before anything is predicted. A step that must
//     rebuild predicts every grain first, rebuilds, then sweeps from the prediction.
//   - Inside a block only the block's end tells whether a later step needed a rebuild:
//     a block runs when the lists are forecast to hold for all its steps
//     (neighbor/stale_forecast.hpp), and if one needed a rebuild after all, the motion
//     saved at the start of an earlier block (state/motion_snapshot.hpp) is put back and
//     the steps since are rerun one by one.
//   - The threads' shares of the ring follow their measured speeds
//     (engine/share_balancer.hpp); which thread runs a slab never changes its bits.
// The bits are those of the plain stepper however the steps are grouped into calls and
// blocks, for any thread count (tests/physics/step_sweep_test).
//
// Nothing here assumes the grain count fixed: every sweep re-cuts the shares from the
// present slabs and sizes its buffers from them (allocating only when they grow).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/function_ref.hpp"
#include "engine/share_balancer.hpp"
#include "engine/step_parts.hpp"
#include "engine/step_probe.hpp"
#include "neighbor/displacement_bounds.hpp"
#include "neighbor/stale_forecast.hpp"
#include "state/motion_snapshot.hpp"

namespace granpipe {

/// How the wavefront stepper schedules its sweeps. Speed only: any choice gives the same
/// bits.
struct WavefrontParams {
    /// Most steps of a block (1: every step on its own).
    std::size_t block_steps = 16;
    /// Block only when the lists are forecast to hold for the whole block (true), or
    /// always (false: tests, to exercise the fallback at every rebuild).
    bool forecast_blocks = true;
    /// Share the ring among the threads by their measured speeds (true), or in equal
    /// parts (false: a schedule that does not depend on timing, for tests that count
    /// blocks and fallbacks).
    bool balance_shares = true;
};

/// What the wavefront stepper did so far (counts; the time split is StepProbe's).
struct SweepStats {
    std::int64_t blocks = 0;         ///< blocks run to the end (a fallback may rerun some)
    std::int64_t blocked_steps = 0;  ///< steps inside those blocks
    std::int64_t single_steps = 0;   ///< steps run on their own, fallback reruns included
    std::int64_t rolled_back = 0;    ///< fallbacks: a block needed a rebuild inside
    std::int64_t rerun_steps = 0;    ///< steps rerun one by one in those fallbacks
};

class WavefrontStepper {
  public:
    explicit WavefrontStepper(const WavefrontParams& params) : params_(params) {}

    /// The shortest block worth running: one needs shares of 2 kMinBlockSteps - 1 slabs per
    /// thread (engine/wavefront.hpp); smaller systems stay in cache anyway, and step slab by
    /// slab, one step per sweep.
    static constexpr std::int64_t kMinBlockSteps = 4;

    /// Runs up to `steps` (>= 1) steps and returns how many ran: stop, when given, is
    /// asked before each single step and each block but a call's only step, and once it
    /// answers true the next step is the call's last. A step whose positions ran away
    /// (RunawayWatch) is the call's last too, and rebuilds no lists.
    std::int64_t advance(const StepParts& parts, std::int64_t steps,
                         const FunctionRef<bool()>& stop);
    /// The store was changed from outside, or another stepper ran: nothing known about
    /// the next positions is carried over.
    void forget();
    void attach_probe(StepProbe* probe) { probe_ = probe; }
    const SweepStats& stats() const { return stats_; }

  private:
    /// Steps the next sweep may take, at most `room`: 1, or a block wide enough for the
    /// shares, forecast to hold (for lists rebuilt now when `rebuilds`), and not room - 1
    /// steps when it can be shorter (the call's last step is not left on its own).
    std::size_t block_levels(const StepParts& parts, std::int64_t room, bool rebuilds);
    /// The threads' shares of the present slabs (first slab of each), re-cut by the
    /// balancer; one share when there are too few slabs for every thread.
    std::span<const std::size_t> cut_shares(const StepParts& parts);
    /// The widest block those shares allow.
    std::size_t widest_block(const StepParts& parts);
    /// True when this step's lists must be rebuilt (found by predicting every grain and
    /// scanning them when its positions are not bounded yet).
    bool lists_stale(const StepParts& parts);
    /// This step's rebuild: every grain predicted first, the lists rebuilt there.
    void rebuild_lists(const StepParts& parts);
    /// Runs `levels` steps as one sweep, from the corrected state (opening a call) or the
    /// prediction; closes_call: its last step corrects only. A block that needed a rebuild
    /// is rerun step by step from the saved motion.
    void sweep(const StepParts& parts, std::size_t levels, bool closes_call);
    /// Before a block that saves the motion: readies snapshot_, into which each slab saves
    /// its motion at the block's first level.
    void save_motion(const StepParts& parts);
    /// A sweep ran through: its bounds, steps and counts kept.
    void keep_sweep(const StepParts& parts, std::size_t levels, bool closes_call);
    /// Merges each level's bounds over the slabs; true when a step of the block after the
    /// first needed a rebuild.
    bool merge_level_moves(const StepParts& parts, std::size_t levels);
    /// A block's step `level` needed a rebuild: back to the saved motion, and on from there
    /// one step at a time up to `end`.
    void roll_back(const StepParts& parts, std::int64_t end, bool closes_call);
    /// One step on its own (reruns of a fallback).
    void single_step(const StepParts& parts, bool closes_call);

    WavefrontParams params_;
    StepProbe* probe_ = nullptr;
    bool predicted_ = false;    // inside advance(): the store holds the next prediction
    bool moves_known_ = false;  // moves_ bounds the displacements of the next positions
    DisplacementBounds moves_;
    std::vector<DisplacementBounds> level_moves_;  // per level and slab of a sweep
    StaleForecast forecast_;
    ShareBalancer balancer_;  // the ring's shares among the threads
    // The motion at the start of a block, taken once every kBlocksPerSnapshot blocks in
    // a row (a fallback reruns from there): valid while nothing but blocks ran since.
    // A rebuild invalidates it, so in a flowing pipe (a rebuild every 5 or so blocks) it
    // is taken once per rebuild interval; the bound caps a fallback's rerun when the
    // lists hold for long (at most 16 blocks of 16 steps, run again one by one).
    static constexpr int kBlocksPerSnapshot = 16;
    MotionSnapshot snapshot_;
    bool snapshot_valid_ = false;
    int blocks_since_snapshot_ = 0;
    std::int64_t snapshot_step_ = 0;
    DisplacementBounds snapshot_moves_;
    SweepStats stats_;
};

}  // namespace granpipe
