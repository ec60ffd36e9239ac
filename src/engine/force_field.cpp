// Contact forces, summed slab by slab (neighbor/slab_partition.hpp) so that the parallel
// sum is deterministic. For each slab, in this order: the weight of its grains, its grain
// pairs in list order (each added to both partners: directly when the partner is in the
// slab or a ghost, into a cross slot when it is a front grain of the next slab), its wall
// pairs (the last slab also takes the ghosts' wall pairs), the flat walls. Then every
// front grain adds its cross slots, and every ghost's total is added to its original.
// Each grain's sum thus has one fixed order (own contributions, then cross or ghost), set
// by the slabs, which depend on the system alone: the same bits for any thread count.
// A small system is one slab, and then this is exactly the plain serial loop
// (compute_forces_reference), bit for bit.
#include "engine/force_field.hpp"

#include <algorithm>

#include "core/parallel_errors.hpp"
#include "core/parallel_range.hpp"
#include "engine/pair_kernel.hpp"

namespace granpipe {

namespace {

// ---------------------------------------------------------------------------------------
// Reference implementation: one serial loop per kind of contact, scattering into both
// partners. The oracle of the slab sum below (bench and tests compare the two).

/// Sets fx, fy, torque of the range [b, e) to zero.
void zero_forces(Particles& p, std::size_t b, std::size_t e) {
    const auto pb = static_cast<std::ptrdiff_t>(b), pe = static_cast<std::ptrdiff_t>(e);
    std::fill(p.fx.begin() + pb, p.fx.begin() + pe, 0.0);
    std::fill(p.fy.begin() + pb, p.fy.begin() + pe, 0.0);
    std::fill(p.torque.begin() + pb, p.torque.begin() + pe, 0.0);
}

/// Starts every owned grain at its weight and every grain ghost at zero. Wall grains and
/// their images are left alone: no contact loop writes them (a wall pair adds to its grain
/// only), so they stay zero (compute_forces in force_field.hpp).
void apply_gravity(Particles& p, const ForceFieldParams& params) {
    const double gx = params.gravity_x, gy = params.gravity_y;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.fx[i] = p.mass[i] * gx;
        p.fy[i] = p.mass[i] * gy;
        p.torque[i] = 0.0;
    }
    zero_forces(p, p.grain_ghost_begin(), p.n_total());
}

/// The grain pairs, each added to both partners in list order.
template <class Law>
void grain_grain(Particles& p, const PairList& pairs, const PairKernel<Law>& kernel,
                 ContactHistory& history) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], j = pairs.j[k];
        PairPush f;
        if (!kernel.template push<Partner::Grain>(i, j, kernel.entry(history.grain_pairs.data(), k),
                                                  f)) {
            continue;
        }
        p.fx[i] += f.fx;
        p.fy[i] += f.fy;
        p.fx[j] -= f.fx;
        p.fy[j] -= f.fy;
        p.torque[i] += f.torque_i;
        p.torque[j] += f.torque_j;
    }
}

/// The wall pairs, added to their grains (wall grains sum nothing).
template <Partner kWall, class Law>
void grain_wall(Particles& p, const PairList& pairs, const PairKernel<Law>& kernel,
                ContactHistory& history) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], w = pairs.j[k];
        PairPush f;
        if (!kernel.template push<kWall>(i, w, kernel.entry(history.wall_pairs.data(), k), f))
            continue;
        p.fx[i] += f.fx;
        p.fy[i] += f.fy;
        p.torque[i] += f.torque_i;
    }
}

/// Both flat walls on every grain.
template <class Law>
void flat_walls(Particles& p, const ForceFieldParams& params, const PairKernel<Law>& kernel,
                ContactHistory& history) {
    for (std::uint32_t i = 0; i < p.n_grains; ++i) {
        kernel.flat_walls(i, params.flat_wall_lo, params.flat_wall_hi,
                          kernel.flat_entries(history.flat_walls.data(), i), p.fx[i], p.fy[i],
                          p.torque[i]);
    }
}

/// The time a history advances by in this evaluation: a step, or nothing in a system's
/// initial evaluation (docs/model.md, H1).
double history_step_s(const ForceFieldParams& params, const ContactHistory& history) {
    return history.advancing ? params.law.dt_s : 0.0;
}

/// Starts keeping history when the law has one (the first evaluation with it).
void keep_history_if_needed(const Particles& p, const NeighborList& neighbors,
                            const ForceFieldParams& params) {
    if (!params.law.has_history()) return;
    neighbors.contact_history().keep(neighbors.grain_pairs().size(), neighbors.wall_pairs().size(),
                                     p.n_grains);
}

/// For the span of one force evaluation: when the history holds (a system's initial
/// evaluation), it is read without advancing (dt 0) and left as it was, whatever the
/// kernel found (a pair apart, a spring beyond a changed cap): H1. The copy is taken only
/// then, outside the step loop.
class HistoryHold {
  public:
    explicit HistoryHold(ContactHistory& h) : h_(h), holds_(h.hold_next) {
        h_.advancing = !holds_;
        h_.hold_next = false;
        if (holds_) {
            grain_pairs_ = h_.grain_pairs;
            wall_pairs_ = h_.wall_pairs;
            flat_walls_ = h_.flat_walls;
        }
    }
    ~HistoryHold() {
        h_.advancing = true;
        if (!holds_) return;
        h_.grain_pairs.swap(grain_pairs_);
        h_.wall_pairs.swap(wall_pairs_);
        h_.flat_walls.swap(flat_walls_);
    }
    HistoryHold(const HistoryHold&) = delete;
    HistoryHold& operator=(const HistoryHold&) = delete;

  private:
    ContactHistory& h_;
    bool holds_;
    std::vector<ContactMemory> grain_pairs_, wall_pairs_, flat_walls_;
};

// ---------------------------------------------------------------------------------------
// Production path: slab by slab.

CrossSums& cross_sums() {
    thread_local CrossSums sums;
    return sums;
}

/// Everything slab s adds (see the file comment), its cross slots for the next slab
/// zeroed first.
template <Partner kWall, class Law>
void slab_contacts(std::size_t s, Particles& p, const NeighborList& neighbors,
                   const ForceFieldParams& params, const PairKernel<Law>& shared_kernel,
                   CrossSums& cross) {
    const PairKernel<Law> kernel = shared_kernel;  // local: stores below cannot alias it
    const SlabPartition& sp = neighbors.slabs();
    const std::size_t slabs = sp.count();
    const std::uint32_t gb = sp.grain_begin[s], ge = sp.grain_begin[s + 1];
    const auto n_grains = static_cast<std::uint32_t>(p.n_grains);
    ContactHistory& history = neighbors.contact_history();
    ContactMemory* const grain_memory = history.grain_pairs.data();
    ContactMemory* const wall_memory = history.wall_pairs.data();
    ContactMemory* const flat_memory = history.flat_walls.data();
    double* __restrict fx = p.fx.data();
    double* __restrict fy = p.fy.data();
    double* __restrict torque = p.torque.data();
    const double* __restrict mass = p.mass.data();

    for (std::uint32_t i = gb; i < ge; ++i) {
        fx[i] = mass[i] * params.gravity_x;
        fy[i] = mass[i] * params.gravity_y;
        torque[i] = 0.0;
    }
    std::ptrdiff_t shift = 0;
    if (s + 1 < slabs) {
        shift = sp.cross_shift(s + 1);
        const auto cb = static_cast<std::ptrdiff_t>(sp.cross_begin[s + 1]);
        const auto ce = static_cast<std::ptrdiff_t>(sp.cross_begin[s + 2]);
        std::fill(cross.fx.begin() + cb, cross.fx.begin() + ce, 0.0);
        std::fill(cross.fy.begin() + cb, cross.fy.begin() + ce, 0.0);
        std::fill(cross.torque.begin() + cb, cross.torque.begin() + ce, 0.0);
    } else {
        zero_forces(p, p.grain_ghost_begin(), p.n_total());  // the ghosts sum here
    }

    const PairList& pairs = neighbors.grain_pairs();
    const std::uint32_t* __restrict pi = pairs.i.data();
    const std::uint32_t* __restrict pj = pairs.j.data();
    for (std::uint32_t k = sp.pair_begin[s]; k < sp.pair_begin[s + 1]; ++k) {
        const std::uint32_t i = pi[k], j = pj[k];
        PairPush f;
        if (!kernel.template push<Partner::Grain>(i, j, kernel.entry(grain_memory, k), f)) continue;
        fx[i] += f.fx;
        fy[i] += f.fy;
        torque[i] += f.torque_i;
        if (j < ge || j >= n_grains) {
            fx[j] -= f.fx;
            fy[j] -= f.fy;
            torque[j] += f.torque_j;
        } else {
            const auto c = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(j) + shift);
            cross.fx[c] -= f.fx;
            cross.fy[c] -= f.fy;
            cross.torque[c] += f.torque_j;
        }
    }

    const PairList& walls = neighbors.wall_pairs();
    for (std::uint32_t k = sp.wall_pair_begin[s]; k < sp.wall_pair_begin[s + 1]; ++k) {
        const std::uint32_t i = walls.i[k], w = walls.j[k];
        PairPush f;
        if (!kernel.template push<kWall>(i, w, kernel.entry(wall_memory, k), f)) continue;
        fx[i] += f.fx;
        fy[i] += f.fy;
        torque[i] += f.torque_i;
    }
    if (params.flat_walls) {
        for (std::uint32_t i = gb; i < ge; ++i) {
            kernel.flat_walls(i, params.flat_wall_lo, params.flat_wall_hi,
                              kernel.flat_entries(flat_memory, i), fx[i], fy[i], torque[i]);
        }
    }
}

/// slab_contacts for the run's law and wall mass: the one dispatch of a slab's sum.
void slab_contacts_of_law(std::size_t s, Particles& p, const NeighborList& neighbors,
                          const ForceFieldParams& params, CrossSums& cross) {
    const double dt = history_step_s(params, neighbors.contact_history());
    with_contact_law(params.law, dt, [&](const auto& law) {
        const PairKernel kernel(law, p);
        if (params.wall_mass_infinite) {
            slab_contacts<Partner::WallInfinite>(s, p, neighbors, params, kernel, cross);
        } else {
            slab_contacts<Partner::WallDensity>(s, p, neighbors, params, kernel, cross);
        }
    });
}

/// Completes the sums of slab s: its front grains add their cross slots; slab 0 (whose
/// grains own all the ghosts: ghosts are images of grains within reach of x = 0, and a
/// slab is at least reach wide) adds the ghosts' totals.
void slab_complete(std::size_t s, Particles& p, const NeighborList& neighbors,
                   const CrossSums& cross) {
    if (s == 0) {
        neighbors.fold_ghost_forces(p);
        return;
    }
    const SlabPartition& sp = neighbors.slabs();
    const std::ptrdiff_t shift = sp.cross_shift(s);
    for (std::uint32_t j = sp.grain_begin[s]; j < sp.front_end[s]; ++j) {
        const auto c = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(j) + shift);
        p.fx[j] += cross.fx[c];
        p.fy[j] += cross.fy[c];
        p.torque[j] += cross.torque[c];
    }
}

// Slab s's sums are final once slab s - 1 (its cross slots) and s itself are done. So
// each thread sums its slabs in order and completes each one right after, except its
// first slab, which waits for the thread below (a barrier); slab 0 waits for the last
// slab (the ghosts).
void all_slabs(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params) {
    const SlabPartition& sp = neighbors.slabs();
    const std::size_t slabs = sp.count();
    const SlabForceSum sum(p, neighbors, params);
    auto own_slabs = [&](std::size_t sb, std::size_t se) {
        for (std::size_t s = sb; s < se; ++s) {
            sum.contacts(s);
            if (s > sb) sum.complete(s);
        }
    };
    if (slabs == 1 || p.n_grains < kParallelMinElements || omp_get_max_threads() == 1) {
        own_slabs(0, slabs);
        sum.complete(0);
        return;
    }
    // Each stretch between barriers is guarded on its own, so that every thread meets
    // the barrier whatever another one threw.
    ParallelErrors errors;
#pragma omp parallel
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t sb = first_slab_of_share(sp, t, threads);
        const std::size_t se = first_slab_of_share(sp, t + 1, threads);
        errors.run([&] { own_slabs(sb, se); });
#pragma omp barrier
        errors.run([&] {
            if (sb < se) sum.complete(sb);
        });
    }
    errors.rethrow_first();
}

}  // namespace

void compute_forces_reference(Particles& p, const NeighborList& neighbors,
                              const ForceFieldParams& params) {
    keep_history_if_needed(p, neighbors, params);
    ContactHistory& history = neighbors.contact_history();
    const HistoryHold hold(history);
    apply_gravity(p, params);
    with_contact_law(params.law, history_step_s(params, history), [&](const auto& law) {
        const PairKernel kernel(law, p);
        grain_grain(p, neighbors.grain_pairs(), kernel, history);
        if (params.wall_mass_infinite) {
            grain_wall<Partner::WallInfinite>(p, neighbors.wall_pairs(), kernel, history);
        } else {
            grain_wall<Partner::WallDensity>(p, neighbors.wall_pairs(), kernel, history);
        }
        if (params.flat_walls) flat_walls(p, params, kernel, history);
    });
    neighbors.fold_ghost_forces(p);
}

void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params) {
    keep_history_if_needed(p, neighbors, params);  // before the hold copies it
    const HistoryHold hold(neighbors.contact_history());
    all_slabs(p, neighbors, params);
}

SlabForceSum::SlabForceSum(Particles& p, const NeighborList& neighbors,
                           const ForceFieldParams& params)
    : p_(p), neighbors_(neighbors), params_(params), cross_(cross_sums()) {
    keep_history_if_needed(p, neighbors, params);
    const std::size_t n = neighbors.slabs().cross_size();
    cross_.fx.resize(n);
    cross_.fy.resize(n);
    cross_.torque.resize(n);
}

void SlabForceSum::contacts(std::size_t s) const {
    slab_contacts_of_law(s, p_, neighbors_, params_, cross_);
}

void SlabForceSum::complete(std::size_t s) const {
    slab_complete(s, p_, neighbors_, cross_);
}

}  // namespace granpipe
