#include "engine/wavefront_stepper.hpp"

#include <omp.h>

#include <algorithm>

#include "core/parallel_range.hpp"
#include "engine/force_field.hpp"
#include "engine/wavefront.hpp"

namespace granpipe {

namespace {

/// The positions the integrator forecasts for one slab, on the thread that finishes it;
/// the capacity is kept from step to step.
struct Forecast {
    std::vector<double> x, y;
};

/// A call's last step for the grains [b, e): corrects them only (the store then holds the
/// corrected state observers read) and bounds the displacements of the positions the
/// predictor will give them next.
DisplacementBounds correct_only(const Integrator& integrator, Particles& p,
                                const NeighborList& lists, std::size_t b, std::size_t e) {
    thread_local Forecast next;
    next.x.resize(e - b);
    next.y.resize(e - b);
    integrator.correct_range(p, b, e);
    integrator.forecast_range(p, b, e, next.x.data(), next.y.data());
    return lists.displacement_since_rebuild(next.x.data(), next.y.data(), b, e);
}

/// Threads that share the ring: all of them for a system large enough to step in parallel.
std::size_t share_count(const Particles& p) {
    const int threads = omp_get_max_threads();
    return p.n_grains >= kParallelMinElements && threads > 1 ? static_cast<std::size_t>(threads)
                                                             : 1;
}

/// The tasks of one sweep (engine/wavefront.hpp) over the pieces of a step: a slab's
/// contacts, and its finish (complete its sums, correct it and predict its next step in
/// one pass, bound its next positions). What the header says of a sweep is done here.
struct SweepTasks {
    const StepParts& parts;
    const SlabForceSum& sum;
    std::span<const std::size_t> shares;        // first slab of each
    std::span<DisplacementBounds> level_moves;  // per level and slab
    MotionSnapshot* save;                       // the motion at level 0 goes here (or not)
    std::size_t levels;
    bool opens_call, closes_call;

    const SlabPartition& slabs() const { return parts.neighbors.slabs(); }
    void predict(std::size_t s) const {
        parts.integrator.predict_range(parts.particles, slabs().grain_begin[s],
                                       slabs().grain_begin[s + 1]);
    }
    bool starts_share(std::size_t s) const {
        return std::find(shares.begin(), shares.end(), s) != shares.end();
    }
    /// Before the tiles. A sweep that opens a call starts from the corrected state: each
    /// slab is predicted just before the first contacts that read it. Those are C_0(s - 1),
    /// in the same shrinking tile, except for the first slab of each share, read by the
    /// tile of the share before: those are predicted here.
    void start() const {
        if (opens_call) {
            for (const std::size_t s : shares) predict(s);
        }
        parts.neighbors.refresh_ghosts(parts.particles);  // what update() does when the lists hold
    }
    void contacts(std::size_t s, std::size_t level) const {
        const std::size_t next = s + 1 == slabs().count() ? 0 : s + 1;
        if (opens_call && level == 0 && !starts_share(next)) predict(next);
        sum.contacts(s);
    }
    void finish(std::size_t s, std::size_t level) const {
        Particles& p = parts.particles;
        const std::size_t b = slabs().grain_begin[s], e = slabs().grain_begin[s + 1];
        sum.complete(s);
        if (save != nullptr && level == 0) save->save(p, b, e);
        DisplacementBounds& moved = level_moves[level * slabs().count() + s];
        if (closes_call && level + 1 == levels) {
            // The call's last step corrects only, its next positions forecast; no contacts
            // read the ghosts after it.
            moved = correct_only(parts.integrator, p, parts.neighbors, b, e);
            return;
        }
        parts.integrator.correct_and_predict_range(p, b, e);
        moved = parts.neighbors.displacement_since_rebuild(p.x.data() + b, p.y.data() + b, b, e);
        if (s == 0) parts.neighbors.refresh_ghosts(p);  // the ghosts follow slab 0
    }
    void operator()(SlabTask kind, std::size_t s, std::size_t level) const {
        if (kind == SlabTask::Contacts) {
            contacts(s, level);
        } else {
            finish(s, level);
        }
    }
};

}  // namespace

void WavefrontStepper::forget() {
    moves_known_ = false;
    snapshot_valid_ = false;
}

std::int64_t WavefrontStepper::advance(const StepParts& parts, std::int64_t steps,
                                       const FunctionRef<bool()>& stop) {
    std::int64_t k = 0;
    while (k < steps) {
        const bool stops = k + 1 >= steps || (stop && stop());
        // A block needs the bounds of its first positions from the step before (not from a
        // scan after a change from outside: the forecast has not seen this state yet).
        const bool known = moves_known_;
        const bool stale = lists_stale(parts);
        const bool ran_away = parts.runaway.sees(moves_);
        const bool last = stops || ran_away;
        const bool rebuild = stale && !ran_away;
        std::size_t levels = known && !last ? block_levels(parts, steps - k, rebuild) : 1;
        if (rebuild) {
            rebuild_lists(parts);
            // The rebuild may have moved grains between slabs: the widest block again.
            if (levels > 1) levels = std::min(levels, widest_block(parts));
            if (levels < 2) levels = 1;  // the step runs on its own, on the new lists
        }
        const auto n = static_cast<std::int64_t>(levels);
        if (n > 2 && n == steps - k - 1) --levels;  // not the call's last step on its own
        const bool closes = last || k + static_cast<std::int64_t>(levels) == steps;
        time_part(probe_, levels > 1 ? &StepProbe::block_s : &StepProbe::single_s,
                  [&] { sweep(parts, levels, closes); });
        k += static_cast<std::int64_t>(levels);
        if (closes) break;
    }
    return k;
}

std::span<const std::size_t> WavefrontStepper::cut_shares(const StepParts& parts) {
    const SlabPartition& sp = parts.neighbors.slabs();
    const std::size_t shares = share_count(parts.particles);
    if (balancer_.shares() != shares) balancer_.reset(shares);  // allocates only then
    const std::span<const std::size_t> cut = balancer_.share_out(sp);
    // More threads than slabs can share (a small system stepped this way): one share.
    static constexpr std::size_t kWholeRing[] = {0};
    if (max_wavefront_levels(sp.count(), cut) == 0) return kWholeRing;
    return cut;
}

std::size_t WavefrontStepper::widest_block(const StepParts& parts) {
    return max_wavefront_levels(parts.neighbors.slabs().count(), cut_shares(parts));
}

std::size_t WavefrontStepper::block_levels(const StepParts& parts, std::int64_t room,
                                           bool rebuilds) {
    if (params_.block_steps < 2 || room < 2) return 1;
    const auto widest = static_cast<std::int64_t>(widest_block(parts));
    if (widest < kMinBlockSteps) return 1;
    const double skin = parts.neighbors.skin();
    const std::int64_t holding =
        rebuilds ? forecast_.steps_holding_after_rebuild(skin) : forecast_.steps_holding(skin);
    std::int64_t levels =
        std::min<std::int64_t>({static_cast<std::int64_t>(params_.block_steps), room, widest});
    if (params_.forecast_blocks) levels = std::min(levels, holding);
    return levels < 2 ? 1 : static_cast<std::size_t>(levels);
}

bool WavefrontStepper::lists_stale(const StepParts& parts) {
    Particles& p = parts.particles;
    if (moves_known_) return parts.neighbors.stale(p, moves_);
    // Nothing bounds this step's positions (the first call, or a change from outside):
    // they are predicted and scanned, as by the plain step.
    if (!predicted_) {
        parts.integrator.predict(p);
        predicted_ = true;
    }
    moves_ = parts.neighbors.displacement_since_rebuild(p);
    moves_known_ = true;
    return parts.neighbors.stale(p, moves_);
}

void WavefrontStepper::rebuild_lists(const StepParts& parts) {
    if (!predicted_) {
        parts.integrator.predict(parts.particles);
        predicted_ = true;
    }
    parts.neighbors.rebuild(parts.particles);
    moves_ = DisplacementBounds{};  // the new lists start from these positions
    moves_known_ = true;
    snapshot_valid_ = false;  // the grains may have been reordered
}

void WavefrontStepper::sweep(const StepParts& parts, std::size_t levels, bool closes_call) {
    const std::size_t slabs = parts.neighbors.slabs().count();
    const std::span<const std::size_t> shares = cut_shares(parts);
    const bool block = levels > 1;
    const bool save = block && (!snapshot_valid_ || blocks_since_snapshot_ >= kBlocksPerSnapshot);
    if (save) save_motion(parts);
    level_moves_.assign(levels * slabs, DisplacementBounds{});
    const SlabForceSum sum(parts.particles, parts.neighbors, parts.forces);
    const SweepTasks tasks{
        parts,  sum,         shares,     level_moves_, save ? &snapshot_ : nullptr,
        levels, !predicted_, closes_call};
    tasks.start();
    const bool parallel = shares.size() > 1;
    const bool balance = block && parallel && params_.balance_shares;
    sweep_wavefront(slabs, shares, levels, parallel, tasks,
                    balance ? balancer_.tile_seconds() : std::span<double>());
    if (balance) balancer_.observe(parts.neighbors.slabs(), levels);
    if (merge_level_moves(parts, levels)) {
        roll_back(parts, parts.step + static_cast<std::int64_t>(levels), closes_call);
        return;
    }
    keep_sweep(parts, levels, closes_call);
}

void WavefrontStepper::save_motion(const StepParts& parts) {
    snapshot_.reserve_for(parts.particles);  // the slabs save into it as the block runs
    snapshot_.save_history(parts.neighbors.contact_history());
    snapshot_step_ = parts.step;
    snapshot_moves_ = moves_;
    blocks_since_snapshot_ = 0;
}

void WavefrontStepper::keep_sweep(const StepParts& parts, std::size_t levels, bool closes_call) {
    const std::size_t slabs = parts.neighbors.slabs().count();
    for (std::size_t level = 0; level < levels; ++level) {
        forecast_.observe(level_moves_[level * slabs], parts.neighbors.rebuilds());
    }
    moves_ = level_moves_[(levels - 1) * slabs];
    moves_known_ = true;
    predicted_ = !closes_call;
    parts.step += static_cast<std::int64_t>(levels);
    if (levels > 1) {
        snapshot_valid_ = true;
        ++blocks_since_snapshot_;
        ++stats_.blocks;
        stats_.blocked_steps += static_cast<std::int64_t>(levels);
    } else {
        snapshot_valid_ = false;  // a step outside blocks: the saved motion is behind it
        ++stats_.single_steps;
    }
}

bool WavefrontStepper::merge_level_moves(const StepParts& parts, std::size_t levels) {
    // Level t's bounds, merged into its first entry, are those of the positions of step
    // n + t + 1; the lists must hold for the steps n + 1 .. n + levels - 1 the block ran
    // with them.
    const std::size_t slabs = parts.neighbors.slabs().count();
    for (std::size_t level = 0; level < levels; ++level) {
        DisplacementBounds& all = level_moves_[level * slabs];
        for (std::size_t s = 1; s < slabs; ++s) all.merge(level_moves_[level * slabs + s]);
        if (level + 1 < levels && parts.neighbors.stale(parts.particles, all)) return true;
    }
    return false;
}

void WavefrontStepper::roll_back(const StepParts& parts, std::int64_t end, bool closes_call) {
    // Back to the saved motion (the blocks since then were exact), and on from there one
    // step at a time.
    Particles& p = parts.particles;
    snapshot_.restore(p);
    snapshot_.restore_history(parts.neighbors.contact_history());
    parts.neighbors.refresh_ghosts(p);
    moves_ = snapshot_moves_;
    moves_known_ = true;
    parts.step = snapshot_step_;
    ++stats_.rolled_back;
    stats_.rerun_steps += end - parts.step;
    predicted_ = true;  // the saved motion holds its step's prediction
    while (parts.step < end) single_step(parts, closes_call && parts.step + 1 == end);
}

void WavefrontStepper::single_step(const StepParts& parts, bool closes_call) {
    const bool stale = lists_stale(parts);
    if (!parts.runaway.sees(moves_) && stale) rebuild_lists(parts);
    sweep(parts, 1, closes_call);
}

}  // namespace granpipe
