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
#include "physics/pair_geometry.hpp"

namespace granpipe {

namespace {

DiscState disc(const Particles& p, std::size_t k) {
    return {p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.radius[k]};
}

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

void grain_grain(Particles& p, const PairList& pairs, const ContactLaw& law) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], j = pairs.j[k];
        const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
        const double rsum = p.radius[i] + p.radius[j];
        const double dist2 = dx * dx + dy * dy;
        if (dist2 >= rsum * rsum) continue;
        const double m_eff = effective_mass(p.mass[i], p.mass[j]);
        const PairFrame pf =
            pair_frame(disc(p, i), disc(p, j), dx, dy, dist2, m_eff, law.contact_point_arm);
        const CartesianForce f = to_cartesian(contact_forces(pf.frame, law), pf.nx, pf.ny);
        p.fx[i] += f.fx;
        p.fy[i] += f.fy;
        p.fx[j] -= f.fx;
        p.fy[j] -= f.fy;
        p.torque[i] -= pf.arm_i * f.tangential;
        p.torque[j] -= pf.arm_j * f.tangential;
    }
}

/// Force of wall grain w on particle i (zero when apart), and the torque change on i.
struct WallPush {
    double fx, fy, dtorque;
};

template <bool kInfiniteWallMass>
inline WallPush wall_push(const Particles& p, std::uint32_t i, std::uint32_t w,
                          const ContactLaw& law) {
    const double dx = p.x[i] - p.x[w], dy = p.y[i] - p.y[w];
    const double rsum = p.radius[i] + p.radius[w];
    const double dist2 = dx * dx + dy * dy;
    if (dist2 >= rsum * rsum) return {0.0, 0.0, 0.0};
    const double m_eff = kInfiniteWallMass ? p.mass[i] : effective_mass(p.mass[i], p.mass[w]);
    const DiscState wall{p.x[w], p.y[w], 0.0, 0.0, 0.0, p.radius[w]};
    const PairFrame pf = pair_frame(disc(p, i), wall, dx, dy, dist2, m_eff, law.contact_point_arm);
    const CartesianForce f = to_cartesian(contact_forces(pf.frame, law), pf.nx, pf.ny);
    return {f.fx, f.fy, pf.arm_i * f.tangential};
}

template <bool kInfiniteWallMass>
void grain_wall(Particles& p, const PairList& pairs, const ContactLaw& law) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], w = pairs.j[k];
        const double dx = p.x[i] - p.x[w], dy = p.y[i] - p.y[w];
        const double rsum = p.radius[i] + p.radius[w];
        if (dx * dx + dy * dy >= rsum * rsum) continue;
        const WallPush f = wall_push<kInfiniteWallMass>(p, i, w, law);
        p.fx[i] += f.fx;
        p.fy[i] += f.fy;
        p.torque[i] -= f.dtorque;
    }
}

/// A flat wall is a disc of infinite radius and mass: the frame has n = (0, +-1) and the
/// wall's surface does not move. Adds both walls' pushes on grain i to (fx, fy, torque).
inline void flat_wall_push(const Particles& p, std::size_t i, const ForceFieldParams& params,
                           double& fx, double& fy, double& torque) {
    const double r = p.radius[i];
    for (int side = 0; side < 2; ++side) {
        const double ny = side == 0 ? 1.0 : -1.0;  // normal from the wall to the grain
        const double gap = side == 0 ? p.y[i] - params.flat_wall_lo : params.flat_wall_hi - p.y[i];
        const double overlap = r - gap;
        if (overlap <= 0.0) continue;
        // n = (0, ny), t = (-ny, 0); the contact point lies on the wall line.
        const double arm = params.law.contact_point_arm ? gap : r;
        const double v_n = p.vy[i] * ny;
        const double v_t = -p.vx[i] * ny - arm * p.omega[i];
        const ContactForces cf = contact_forces({overlap, v_n, v_t, p.mass[i]}, params.law);
        const CartesianForce f = to_cartesian(cf, 0.0, ny);
        fx += f.fx;
        fy += f.fy;
        torque -= arm * f.tangential;
    }
}

void flat_walls(Particles& p, const ForceFieldParams& params) {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        flat_wall_push(p, i, params, p.fx[i], p.fy[i], p.torque[i]);
    }
}

// ---------------------------------------------------------------------------------------
// Production path: slab by slab.

CrossSums& cross_sums() {
    thread_local CrossSums sums;
    return sums;
}

/// Everything slab s adds (see the file comment), its cross slots for the next slab
/// zeroed first.
template <bool kInfiniteWallMass>
void slab_contacts(std::size_t s, Particles& p, const NeighborList& neighbors,
                   const ForceFieldParams& params, CrossSums& cross) {
    const SlabPartition& sp = neighbors.slabs();
    const std::size_t slabs = sp.count();
    const std::uint32_t gb = sp.grain_begin[s], ge = sp.grain_begin[s + 1];
    const auto n_grains = static_cast<std::uint32_t>(p.n_grains);
    const ContactLaw law = params.law;  // local: stores below cannot alias it
    double* __restrict fx = p.fx.data();
    double* __restrict fy = p.fy.data();
    double* __restrict torque = p.torque.data();
    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict vx = p.vx.data();
    const double* __restrict vy = p.vy.data();
    const double* __restrict omega = p.omega.data();
    const double* __restrict radius = p.radius.data();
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
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double rsum = radius[i] + radius[j];
        const double dist2 = dx * dx + dy * dy;
        if (dist2 >= rsum * rsum) continue;
        const double m_eff = effective_mass(mass[i], mass[j]);
        const PairFrame pf = pair_frame({x[i], y[i], vx[i], vy[i], omega[i], radius[i]},
                                        {x[j], y[j], vx[j], vy[j], omega[j], radius[j]}, dx, dy,
                                        dist2, m_eff, law.contact_point_arm);
        const CartesianForce f = to_cartesian(contact_forces(pf.frame, law), pf.nx, pf.ny);
        fx[i] += f.fx;
        fy[i] += f.fy;
        torque[i] -= pf.arm_i * f.tangential;
        if (j < ge || j >= n_grains) {
            fx[j] -= f.fx;
            fy[j] -= f.fy;
            torque[j] -= pf.arm_j * f.tangential;
        } else {
            const auto c = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(j) + shift);
            cross.fx[c] -= f.fx;
            cross.fy[c] -= f.fy;
            cross.torque[c] -= pf.arm_j * f.tangential;
        }
    }

    const PairList& walls = neighbors.wall_pairs();
    for (std::uint32_t k = sp.wall_pair_begin[s]; k < sp.wall_pair_begin[s + 1]; ++k) {
        const std::uint32_t i = walls.i[k], w = walls.j[k];
        const double dx = x[i] - x[w], dy = y[i] - y[w];
        const double rsum = radius[i] + radius[w];
        if (dx * dx + dy * dy >= rsum * rsum) continue;
        const WallPush f = wall_push<kInfiniteWallMass>(p, i, w, law);
        fx[i] += f.fx;
        fy[i] += f.fy;
        torque[i] -= f.dtorque;
    }
    if (params.flat_walls) {
        for (std::uint32_t i = gb; i < ge; ++i) {
            flat_wall_push(p, i, params, fx[i], fy[i], torque[i]);
        }
    }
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
    apply_gravity(p, params);
    grain_grain(p, neighbors.grain_pairs(), params.law);
    if (params.wall_mass_infinite) {
        grain_wall<true>(p, neighbors.wall_pairs(), params.law);
    } else {
        grain_wall<false>(p, neighbors.wall_pairs(), params.law);
    }
    if (params.flat_walls) flat_walls(p, params);
    neighbors.fold_ghost_forces(p);
}

void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params) {
    all_slabs(p, neighbors, params);
}

SlabForceSum::SlabForceSum(Particles& p, const NeighborList& neighbors,
                           const ForceFieldParams& params)
    : p_(p), neighbors_(neighbors), params_(params), cross_(cross_sums()) {
    const std::size_t n = neighbors.slabs().cross_size();
    cross_.fx.resize(n);
    cross_.fy.resize(n);
    cross_.torque.resize(n);
}

void SlabForceSum::contacts(std::size_t s) const {
    if (params_.wall_mass_infinite) {
        slab_contacts<true>(s, p_, neighbors_, params_, cross_);
    } else {
        slab_contacts<false>(s, p_, neighbors_, params_, cross_);
    }
}

void SlabForceSum::complete(std::size_t s) const {
    slab_complete(s, p_, neighbors_, cross_);
}

}  // namespace granpipe
