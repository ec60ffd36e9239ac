#include "engine/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "core/parallel_range.hpp"
#include "engine/wavefront.hpp"
#include "integrate/gear.hpp"
#include "integrate/velocity_verlet.hpp"

namespace granpipe {

namespace {
double largest_radius(const Particles& p) {
    double r = 0.0;
    for (std::size_t k = 0; k < p.n_local(); ++k) r = std::max(r, p.radius[k]);
    return r;
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, double dt) {
    if (kind == IntegratorKind::VelocityVerlet) {
        return std::make_unique<VelocityVerletIntegrator>(dt);
    }
    return std::make_unique<GearIntegrator>(dt);
}
}  // namespace

Simulation::Simulation(Particles particles, const SimulationParams& params)
    : particles_(std::move(particles)),
      params_(params),
      neighbors_(params.length_m, params.skin_m, largest_radius(particles_)),
      integrator_(make_integrator(params.integrator, params.dt_s)) {
    neighbors_.set_grains_per_slab(params.grains_per_slab);
    reinitialise();
}

void Simulation::reinitialise() {
    moves_known_ = false;
    neighbors_.setup_walls(particles_);  // walls may have been edited too
    neighbors_.rebuild(particles_);
    particles_.prefer_huge_pages();  // the store now holds its ghosts too
    compute_forces(particles_, neighbors_, params_.forces);
    wall_forces_zero_ = true;
    integrator_->initialise(particles_);
}

void Simulation::restore(std::int64_t step, const std::vector<double>& x_ref,
                         const std::vector<double>& y_ref, std::int64_t rebuilds) {
    moves_known_ = false;
    step_ = step;
    neighbors_.rebuild_from_reference(particles_, x_ref, y_ref);
    neighbors_.set_rebuilds(rebuilds);
}

namespace {
/// The next positions the corrector forecasts for one slab, on the thread that corrects
/// it; the capacity is kept from step to step.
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
    integrator.correct_range(p, b, e, next.x.data(), next.y.data());
    return lists.displacement_since_rebuild(next.x.data(), next.y.data(), b, e);
}
}  // namespace

void Simulation::advance(std::int64_t steps, const FunctionRef<bool()>& stop) {
    using Clock = std::chrono::steady_clock;
    // The time split of sweep_stats(): each part's wall-clock time less its rebuilds'.
    auto timed = [&](double& seconds, auto&& part) {
        const double rebuilt = neighbors_.rebuild_seconds();
        const auto t0 = Clock::now();
        part();
        const double span = std::chrono::duration<double>(Clock::now() - t0).count();
        seconds += span - (neighbors_.rebuild_seconds() - rebuilt);
    };
    const double rebuilt_before = neighbors_.rebuild_seconds();
    std::int64_t k = 0;
    while (k < steps) {
        const bool last = k + 1 == steps || (stop && stop()) || ran_away();
        const std::size_t levels = last ? 0 : block_levels(steps - k);
        if (levels > 0) {
            const bool closes = k + static_cast<std::int64_t>(levels) == steps;
            timed(stats_.block_s, [&] { step_block(levels, closes); });
            k += static_cast<std::int64_t>(levels);
            continue;
        }
        timed(stats_.single_s, [&] { step_once(last); });
        if (last) break;
        ++k;
    }
    stats_.rebuild_s += neighbors_.rebuild_seconds() - rebuilt_before;
}

std::size_t Simulation::block_levels(std::int64_t room) {
    const SlabPartition& sp = neighbors_.slabs();
    const std::size_t slabs = sp.count();
    // The bounds of this step's positions must be known (the store holds its prediction,
    // or the corrected state of the step before when the block opens a call).
    if (params_.block_steps < 2 || room < 2 || !moves_known_ || ran_away()) return 0;
    // The slabs shared out among the threads; the most levels the shares allow.
    const bool parallel = particles_.n_grains >= kParallelMinElements && omp_get_max_threads() > 1;
    const std::size_t shares = parallel ? static_cast<std::size_t>(omp_get_max_threads()) : 1;
    if (balancer_.shares() != shares) balancer_.reset(shares);  // allocates only then
    auto share_out = [&] {
        return static_cast<std::int64_t>(max_wavefront_levels(slabs, balancer_.share_out(sp)));
    };
    // Blocks only where they pay for themselves: in a system, and with thread shares,
    // wide enough for blocks of kMinBlockSteps (smaller systems stay in cache anyway).
    const std::int64_t widest = share_out();
    if (widest < kMinBlockSteps) return 0;
    const bool rebuild = neighbors_.stale(particles_, moves_);
    const std::int64_t holding = rebuild ? forecast_.steps_holding_after_rebuild(neighbors_.skin())
                                         : forecast_.steps_holding(neighbors_.skin());
    std::int64_t levels =
        std::min<std::int64_t>({static_cast<std::int64_t>(params_.block_steps), room, widest});
    if (params_.forecast_blocks) levels = std::min(levels, holding);
    if (levels < 2) return 0;
    if (rebuild) {
        // This step's rebuild, as step_once would do it (every grain predicted first);
        // the block then starts from the new lists, with no displacement since. The
        // rebuild may have moved grains between slabs: the shares and the widest block again.
        if (!predicted_) {
            integrator_->predict(particles_);
            predicted_ = true;
        }
        neighbors_.rebuild(particles_);
        moves_ = DisplacementBounds{};
        snapshot_valid_ = false;  // the grains may have been reordered
        levels = std::min(levels, share_out());
        if (levels < 2) return 0;  // the step runs on its own, on the new lists
    }
    // One step shorter rather than leave the call's last step on its own.
    if (levels == room - 1 && levels > 2) --levels;
    return static_cast<std::size_t>(levels);
}

void Simulation::step_block(std::size_t levels, bool closes_call) {
    Particles& p = particles_;
    const Integrator& integrator = *integrator_;
    const SlabPartition& sp = neighbors_.slabs();
    const std::size_t slabs = sp.count();
    const std::span<const std::size_t> shares = balancer_.first();
    auto predict_slab = [&](std::size_t s) {
        integrator.predict_range(p, sp.grain_begin[s], sp.grain_begin[s + 1]);
    };
    // A block that opens a call starts from the corrected state, as step_once does: each
    // slab is predicted just before the first contacts that read it. Those are C_0(s - 1),
    // in the same shrinking tile, except for the first slab of each share, read by the
    // tile of the share before: those are predicted here, before the tiles run.
    const bool opens_call = !predicted_;
    auto starts_share = [&](std::size_t s) {
        return std::find(shares.begin(), shares.end(), s) != shares.end();
    };
    if (opens_call) {
        for (const std::size_t s : shares) predict_slab(s);
    }
    const bool save = !snapshot_valid_ || blocks_since_snapshot_ >= kBlocksPerSnapshot;
    if (save) {
        snapshot_.reserve_for(p);
        snapshot_step_ = step_;
        snapshot_moves_ = moves_;
        blocks_since_snapshot_ = 0;
    }
    level_moves_.assign(levels * slabs, DisplacementBounds{});
    neighbors_.refresh_ghosts(p);  // what update() does when the lists hold

    const SlabForceSum sum(p, neighbors_, params_.forces);
    auto task = [&](SlabTask kind, std::size_t s, std::size_t level) {
        if (kind == SlabTask::Contacts) {
            const std::size_t next = s + 1 == slabs ? 0 : s + 1;
            if (opens_call && level == 0 && !starts_share(next)) predict_slab(next);
            sum.contacts(s);
            return;
        }
        const std::size_t b = sp.grain_begin[s], e = sp.grain_begin[s + 1];
        sum.complete(s);
        if (save && level == 0) snapshot_.save(p, b, e);
        DisplacementBounds& moved = level_moves_[level * slabs + s];
        if (closes_call && level + 1 == levels) {
            // The call's last step corrects only, its next positions forecast, as in
            // step_once(true); no contacts read the ghosts after it.
            moved = correct_only(integrator, p, neighbors_, b, e);
            return;
        }
        integrator.correct_and_predict_range(p, b, e);
        moved = neighbors_.displacement_since_rebuild(p.x.data() + b, p.y.data() + b, b, e);
        if (s == 0) neighbors_.refresh_ghosts(p);  // the ghosts follow slab 0
    };
    const bool parallel = balancer_.shares() > 1;
    const bool balance = parallel && params_.balance_shares;
    sweep_wavefront(slabs, shares, levels, parallel, task,
                    balance ? balancer_.tile_seconds() : std::span<double>());
    if (balance) balancer_.observe(sp, levels);

    // Level t's bounds, merged into its first entry, are those of the positions of step
    // n + t + 1; the lists must hold for the steps n + 1 .. n + levels - 1 the block ran
    // with them.
    auto level_bounds = [&](std::size_t level) -> DisplacementBounds& {
        return level_moves_[level * slabs];
    };
    for (std::size_t level = 0; level < levels; ++level) {
        for (std::size_t s = 1; s < slabs; ++s) {
            level_bounds(level).merge(level_moves_[level * slabs + s]);
        }
        if (level + 1 < levels && neighbors_.stale(p, level_bounds(level))) {
            // A step of the block needed a rebuild: back to the saved motion (the blocks
            // since then were exact), and on from there one step at a time.
            const std::int64_t end = step_ + static_cast<std::int64_t>(levels);
            snapshot_.restore(p);
            neighbors_.refresh_ghosts(p);
            moves_ = snapshot_moves_;
            step_ = snapshot_step_;
            ++stats_.rolled_back;
            stats_.rerun_steps += end - step_;
            predicted_ = true;  // the saved motion holds its step's prediction
            while (step_ < end) step_once(closes_call && step_ + 1 == end);
            return;
        }
    }
    for (std::size_t level = 0; level < levels; ++level) {
        forecast_.observe(level_bounds(level), neighbors_.rebuilds());
    }
    moves_ = level_bounds(levels - 1);
    predicted_ = !closes_call;
    step_ += static_cast<std::int64_t>(levels);
    snapshot_valid_ = true;
    ++blocks_since_snapshot_;
    ++stats_.blocks;
    stats_.blocked_steps += static_cast<std::int64_t>(levels);
}

void Simulation::update_lists() {
    Particles& p = particles_;
    if (!moves_known_ && runaway_d2_ > 0.0 && neighbors_.x_ref().size() == p.n_grains) {
        // The bounds the lists would find themselves, so that a runaway is seen first.
        moves_ = neighbors_.displacement_since_rebuild(p.x.data(), p.y.data(), 0, p.n_grains);
        moves_known_ = true;
    }
    if (ran_away()) {
        // No neighbour search over positions that left physics (grains kilometres away
        // would all fall into the border cells); this step is the call's last.
        neighbors_.refresh_ghosts(p);
        return;
    }
    neighbors_.update(p, moves_known_ ? &moves_ : nullptr);
}

void Simulation::step_once(bool last) {
    Particles& p = particles_;
    const Integrator& integrator = *integrator_;
    // After the force sum each slab is finished in place as soon as its forces are final
    // (while it is in cache): inside a run of steps corrected and predicted in one pass,
    // at the end of the run corrected only, the next positions forecast instead. Either
    // way the displacements of its next positions are bounded for the next step's lists.
    auto correct_and_predict = [&](std::size_t s, std::size_t b, std::size_t e) {
        integrator.correct_and_predict_range(p, b, e);
        slab_moves_[s] =
            neighbors_.displacement_since_rebuild(p.x.data() + b, p.y.data() + b, b, e);
    };
    auto correct = [&](std::size_t s, std::size_t b, std::size_t e) {
        slab_moves_[s] = correct_only(integrator, p, neighbors_, b, e);
    };
    const SlabHook finish = last ? SlabHook(correct) : SlabHook(correct_and_predict);
    // Each slab predicted just ahead of the first contacts that read it; the ghosts follow
    // slab 0, which owns them.
    auto predict = [&](std::size_t s, std::size_t b, std::size_t e) {
        integrator.predict_range(p, b, e);
        if (s == 0) neighbors_.refresh_ghosts(p);
    };
    SlabHook before;
    if (predicted_) {
        // The last step predicted this one; moves_ bounds its positions.
        update_lists();
    } else if (moves_known_ && !neighbors_.stale(p, moves_)) {
        before = predict;  // the lists hold for the forecast positions
    } else {
        // A rebuild, or an unknown state: every grain is predicted before the lists are
        // rebuilt at the predicted positions.
        integrator.predict(p);
        update_lists();
    }
    slab_moves_.assign(neighbors_.slabs().count(), DisplacementBounds{});
    compute_forces(p, neighbors_, params_.forces, wall_forces_zero_, {before, finish});
    wall_forces_zero_ = true;
    moves_ = DisplacementBounds{};
    for (const DisplacementBounds& d : slab_moves_) moves_.merge(d);
    moves_known_ = true;
    forecast_.observe(moves_, neighbors_.rebuilds());
    snapshot_valid_ = false;  // a step outside blocks: the saved motion is behind it
    predicted_ = !last;
    ++step_;
}

}  // namespace granpipe
