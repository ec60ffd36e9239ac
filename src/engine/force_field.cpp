#include "engine/force_field.hpp"

#include <algorithm>

#include "physics/pair_geometry.hpp"

namespace granpipe {

namespace {

DiscState disc(const Particles& p, std::size_t k) {
    return {p.x[k], p.y[k], p.vx[k], p.vy[k], p.omega[k], p.radius[k]};
}

void apply_gravity(Particles& p, const ForceFieldParams& params) {
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.torque.begin(), p.torque.end(), 0.0);
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.fx[i] = p.mass[i] * params.gravity_x;
        p.fy[i] = p.mass[i] * params.gravity_y;
    }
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

template <bool kInfiniteWallMass>
void grain_wall(Particles& p, const PairList& pairs, const ContactLaw& law) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.i[k], w = pairs.j[k];
        const double dx = p.x[i] - p.x[w], dy = p.y[i] - p.y[w];
        const double rsum = p.radius[i] + p.radius[w];
        const double dist2 = dx * dx + dy * dy;
        if (dist2 >= rsum * rsum) continue;
        const double m_eff =
            kInfiniteWallMass ? p.mass[i] : effective_mass(p.mass[i], p.mass[w]);
        const DiscState wall{p.x[w], p.y[w], 0.0, 0.0, 0.0, p.radius[w]};
        const PairFrame pf = pair_frame(disc(p, i), wall, dx, dy, dist2, m_eff, law.contact_point_arm);
        const CartesianForce f = to_cartesian(contact_forces(pf.frame, law), pf.nx, pf.ny);
        p.fx[i] += f.fx;
        p.fy[i] += f.fy;
        p.torque[i] -= pf.arm_i * f.tangential;
    }
}

/// A flat wall is a disc of infinite radius and mass: the frame has n = (0, +-1) and the
/// wall's surface does not move.
void flat_walls(Particles& p, const ForceFieldParams& params) {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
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
            const ContactForces cf =
                contact_forces({overlap, v_n, v_t, p.mass[i]}, params.law);
            const CartesianForce f = to_cartesian(cf, 0.0, ny);
            p.fx[i] += f.fx;
            p.fy[i] += f.fy;
            p.torque[i] -= arm * f.tangential;
        }
    }
}

}  // namespace

void compute_forces(Particles& p, const NeighborList& neighbors, const ForceFieldParams& params) {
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

}  // namespace granpipe
