// Contact forces in two passes, so that the parallel sum is deterministic:
//   1. every grain-grain pair's force and torques into a per-pair buffer (parallel over
//      pairs; each pair written by one thread);
//   2. every grain gathers its contributions in a fixed order (parallel over grains):
//      gravity, its pairs as j (increasing pair index), its pairs as i, its wall-grain
//      pairs, flat walls, then its periodic ghost's total.
// That order is exactly the order in which the serial reference loop
// (compute_forces_reference) adds them, so both give the same bits, for any number of
// threads. Walls gather nothing: they do not move. On one thread, or for small systems,
// the reference loop itself runs (it is faster serially and gives the same bits).
#include "engine/force_field.hpp"

#include <algorithm>

#include "integrate/parallel_range.hpp"
#include "physics/pair_geometry.hpp"

namespace granpipe {

namespace {

DiscState disc(const Particles& p, std::size_t k) {
    return {p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.radius[k]};
}

// ---------------------------------------------------------------------------------------
// Reference implementation: one serial loop per kind of contact, scattering into both
// partners. The oracle of the gather below (bench and tests compare the two).

/// Sets fx, fy, torque of the range [b, e) to zero.
void zero_forces(Particles& p, std::size_t b, std::size_t e) {
    const auto pb = static_cast<std::ptrdiff_t>(b), pe = static_cast<std::ptrdiff_t>(e);
    std::fill(p.fx.begin() + pb, p.fx.begin() + pe, 0.0);
    std::fill(p.fy.begin() + pb, p.fy.begin() + pe, 0.0);
    std::fill(p.torque.begin() + pb, p.torque.begin() + pe, 0.0);
}

/// Starts every owned grain at its weight and every grain ghost at zero. Wall grains and
/// their images are zeroed too, but only when asked: no contact loop writes them (a wall
/// pair adds to its grain only), so they stay zero from one step to the next, and at large
/// sizes (two wall grains per grain) zeroing them every step cost more than the gravity.
void apply_gravity(Particles& p, const ForceFieldParams& params, bool zero_walls) {
    const double gx = params.gravity_x, gy = params.gravity_y;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.fx[i] = p.mass[i] * gx;
        p.fy[i] = p.mass[i] * gy;
        p.torque[i] = 0.0;
    }
    if (zero_walls) zero_forces(p, p.n_grains, p.grain_ghost_begin());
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
// Production path: pair buffer, then gather.

/// Per-pair results of pass 1: force on i (on j the opposite) and the two torque terms
/// a_i F_S, a_j F_S. Zero for pairs in the list that do not touch. Per calling thread,
/// capacity reused from step to step (no allocation once the lists stop growing).
struct PairForceBuffer {
    std::vector<double> fx, fy, torque_i, torque_j;
    void resize(std::size_t n) {
        fx.resize(n);
        fy.resize(n);
        torque_i.resize(n);
        torque_j.resize(n);
    }
};

PairForceBuffer& pair_buffer() {
    thread_local PairForceBuffer buffer;
    return buffer;
}

/// Pass 1 over pairs [b, e): the same arithmetic as grain_grain; a listed pair that does
/// not touch yields zeros. (Most listed pairs are within the skin but apart; a branch-free
/// version pays the square roots and divisions for all of them and is slower without
/// AVX-512 gathers: measured, docs/performance.md.)
void pair_forces(std::size_t b, std::size_t e, const Particles& p, const PairList& pairs,
                 const ContactLaw& law_in, PairForceBuffer& out) {
    const ContactLaw law = law_in;  // local: stores below cannot alias it
    const std::uint32_t* __restrict pi = pairs.i.data();
    const std::uint32_t* __restrict pj = pairs.j.data();
    const double* __restrict x = p.x.data();
    const double* __restrict y = p.y.data();
    const double* __restrict vx = p.vx.data();
    const double* __restrict vy = p.vy.data();
    const double* __restrict omega = p.omega.data();
    const double* __restrict radius = p.radius.data();
    const double* __restrict mass = p.mass.data();
    double* __restrict ofx = out.fx.data();
    double* __restrict ofy = out.fy.data();
    double* __restrict oti = out.torque_i.data();
    double* __restrict otj = out.torque_j.data();
    for (std::size_t k = b; k < e; ++k) {
        const std::uint32_t i = pi[k], j = pj[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double rsum = radius[i] + radius[j];
        const double dist2 = dx * dx + dy * dy;
        if (dist2 >= rsum * rsum) {
            ofx[k] = ofy[k] = oti[k] = otj[k] = 0.0;
            continue;
        }
        const double m_eff = effective_mass(mass[i], mass[j]);
        const PairFrame pf = pair_frame({x[i], y[i], vx[i], vy[i], omega[i], radius[i]},
                                        {x[j], y[j], vx[j], vy[j], omega[j], radius[j]}, dx, dy,
                                        dist2, m_eff, law.contact_point_arm);
        const CartesianForce f = to_cartesian(contact_forces(pf.frame, law), pf.nx, pf.ny);
        ofx[k] = f.fx;
        ofy[k] = f.fy;
        oti[k] = pf.arm_i * f.tangential;
        otj[k] = pf.arm_j * f.tangential;
    }
}

/// Sums of one particle's contributions, in the reference order (see the file comment).
struct Gathered {
    double fx, fy, torque;
};

template <bool kInfiniteWallMass>
inline Gathered gather_contacts(const Particles& p, std::uint32_t m, Gathered acc,
                                const ContactIndex& index, const PairForceBuffer& buf,
                                const PairList& walls, const ContactLaw& law) {
    for (std::uint32_t q = index.incoming_begin[m]; q < index.incoming_begin[m + 1]; ++q) {
        const std::uint32_t k = index.incoming[q];
        acc.fx -= buf.fx[k];
        acc.fy -= buf.fy[k];
        acc.torque -= buf.torque_j[k];
    }
    for (std::uint32_t k = index.own_begin[m]; k < index.own_begin[m + 1]; ++k) {
        acc.fx += buf.fx[k];
        acc.fy += buf.fy[k];
        acc.torque -= buf.torque_i[k];
    }
    for (std::uint32_t k = index.wall_begin[m]; k < index.wall_begin[m + 1]; ++k) {
        const std::uint32_t w = walls.j[k];
        const double dx = p.x[m] - p.x[w], dy = p.y[m] - p.y[w];
        const double rsum = p.radius[m] + p.radius[w];
        if (dx * dx + dy * dy >= rsum * rsum) continue;
        const WallPush f = wall_push<kInfiniteWallMass>(p, m, w, law);
        acc.fx += f.fx;
        acc.fy += f.fy;
        acc.torque -= f.dtorque;
    }
    return acc;
}

/// Pass 2 over owned grains [b, e): writes fx, fy, torque of each grain and of its ghost.
template <bool kInfiniteWallMass>
void gather_forces(std::size_t b, std::size_t e, Particles& p, const NeighborList& neighbors,
                   const PairForceBuffer& buf, const ForceFieldParams& params) {
    const ContactIndex& index = neighbors.contact_index(p);  // built by compute_forces
    const PairList& walls = neighbors.wall_pairs();
    for (std::size_t i = b; i < e; ++i) {
        const auto m = static_cast<std::uint32_t>(i);
        Gathered acc{p.mass[i] * params.gravity_x, p.mass[i] * params.gravity_y, 0.0};
        acc = gather_contacts<kInfiniteWallMass>(p, m, acc, index, buf, walls, params.law);
        if (params.flat_walls) flat_wall_push(p, i, params, acc.fx, acc.fy, acc.torque);
        const std::uint32_t g = index.ghost_of[i];
        if (g != ContactIndex::kNoGhost) {
            const Gathered ghost = gather_contacts<kInfiniteWallMass>(p, g, {0.0, 0.0, 0.0}, index,
                                                                      buf, walls, params.law);
            p.fx[g] = ghost.fx;
            p.fy[g] = ghost.fy;
            p.torque[g] = ghost.torque;
            acc.fx += ghost.fx;
            acc.fy += ghost.fy;
            acc.torque += ghost.torque;
        }
        p.fx[i] = acc.fx;
        p.fy[i] = acc.fy;
        p.torque[i] = acc.torque;
    }
}

bool index_matches(const Particles& p, const NeighborList& neighbors) {
    const ContactIndex& index = neighbors.contact_index(p);  // builds it (serial) if stale
    return index.own_begin.size() == p.n_total() + 1 && index.ghost_of.size() == p.n_grains;
}

}  // namespace

void compute_forces_reference(Particles& p, const NeighborList& neighbors,
                              const ForceFieldParams& params, bool walls_zeroed) {
    apply_gravity(p, params, !walls_zeroed);
    grain_grain(p, neighbors.grain_pairs(), params.law);
    if (params.wall_mass_infinite) {
        grain_wall<true>(p, neighbors.wall_pairs(), params.law);
    } else {
        grain_wall<false>(p, neighbors.wall_pairs(), params.law);
    }
    if (params.flat_walls) flat_walls(p, params);
    neighbors.fold_ghost_forces(p);
}

void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params,
                    bool walls_zeroed) {
    // One thread, or too few grains to share: the scatter loops are faster than the two
    // passes and give the same bits. Also when the lists carry no gather index.
    if (p.n_grains < kParallelMinElements || omp_get_max_threads() == 1 ||
        !index_matches(p, neighbors)) {
        compute_forces_reference(p, neighbors, params, walls_zeroed);
        return;
    }
    const PairList& pairs = neighbors.grain_pairs();
    PairForceBuffer& buf = pair_buffer();
    buf.resize(pairs.size());
    parallel_range(pairs.size(), [&](std::size_t b, std::size_t e) {
        pair_forces(b, e, p, pairs, params.law, buf);
    });
    // Wall grains and their images never move and gather nothing: zero, as in the reference.
    if (!walls_zeroed) zero_forces(p, p.n_grains, p.grain_ghost_begin());
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        if (params.wall_mass_infinite) {
            gather_forces<true>(b, e, p, neighbors, buf, params);
        } else {
            gather_forces<false>(b, e, p, neighbors, buf, params);
        }
    });
}

}  // namespace granpipe
