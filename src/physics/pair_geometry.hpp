// From two bodies' state to the contact frame, and from the law's forces back to
// Cartesian forces and torques. Shared by every contact (grain-grain, grain-wall grain,
// grain-flat wall) through the one pair kernel (engine/pair_kernel.hpp).
#pragma once

#include <cmath>

#include "physics/contact_law.hpp"

namespace granpipe {

/// One side of a contact: position, velocity, spin and radius (SI).
struct DiscState {
    double x, y, vx, vy, omega, radius;
};

/// The frame of a touching pair, its unit normal n (from j to i) and the lever arms
/// of the tangential force on i and on j (m).
struct PairFrame {
    ContactFrame frame;
    double nx, ny;
    double arm_i, arm_j;
};

/// Builds the frame for discs i and j whose centre distance squared is dist2 > 0 and
/// below (r_i + r_j)^2. The tangent is t = (-n_y, n_x).
[[gnu::always_inline]] inline PairFrame pair_frame(const DiscState& i, const DiscState& j,
                                                   double dx, double dy, double dist2, double m_eff,
                                                   bool contact_point_arm) {
    const double dist = std::sqrt(dist2);
    const double inv = 1.0 / dist;
    const double nx = dx * inv;
    const double ny = dy * inv;
    const double overlap = i.radius + j.radius - dist;
    const double arm_i = contact_point_arm ? i.radius - 0.5 * overlap : i.radius;
    const double arm_j = contact_point_arm ? j.radius - 0.5 * overlap : j.radius;
    const double dvx = i.vx - j.vx;
    const double dvy = i.vy - j.vy;
    const double v_n = dvx * nx + dvy * ny;
    const double v_t = -dvx * ny + dvy * nx - (arm_i * i.omega + arm_j * j.omega);
    return {{overlap, v_n, v_t, m_eff}, nx, ny, arm_i, arm_j};
}

/// The frame of disc i against a flat wall, a disc of infinite radius and mass whose
/// surface does not move: n = (0, ny) from the wall to the grain (ny = +1 for the lower
/// wall, -1 for the upper), `gap` the distance from the centre to the wall line (below
/// r_i), t = (-ny, 0). The contact point lies on the line, so the contact-point arm is the
/// gap. The wall side has no arm.
[[gnu::always_inline]] inline PairFrame flat_wall_frame(const DiscState& i, double ny, double gap,
                                                        double m_eff, bool contact_point_arm) {
    const double overlap = i.radius - gap;
    const double arm = contact_point_arm ? gap : i.radius;
    const double v_n = i.vy * ny;
    const double v_t = -i.vx * ny - arm * i.omega;
    return {{overlap, v_n, v_t, m_eff}, 0.0, ny, arm, 0.0};
}

/// Cartesian force on i (on j: the opposite) and F_S: the torque on a side with lever
/// arm a is -a F_S.
struct CartesianForce {
    double fx, fy, tangential;
};

inline CartesianForce to_cartesian(const ContactForces& f, double nx, double ny) {
    return {f.normal * nx - f.tangential * ny, f.normal * ny + f.tangential * nx, f.tangential};
}

/// What one contact adds: the force on i (on j the opposite) and the torques on i and j.
struct PairPush {
    double fx, fy, torque_i, torque_j;
};

/// The law applied to one touching contact (docs/model.md): its forces in the frame,
/// then on the two sides. r_eff and rolling_speed (v_r = R_eff (w_i - w_j)) are read only
/// by a law with rolling resistance; spring_m and roll_m are the contact's history, read
/// and advanced only by a law that keeps one.
template <class Law>
[[gnu::always_inline]] inline PairPush contact_push(const Law& law, const PairFrame& pf,
                                                    double r_eff, double rolling_speed,
                                                    double& spring_m, double& roll_m) {
    const ContactForces f = law.forces(pf.frame, rolling_speed, spring_m, roll_m);
    const CartesianForce c = to_cartesian(f, pf.nx, pf.ny);
    PairPush push{c.fx, c.fy, -(pf.arm_i * c.tangential), -(pf.arm_j * c.tangential)};
    if constexpr (Law::kRolling) {
        push.torque_i += r_eff * f.rolling;  // (R2)
        push.torque_j -= r_eff * f.rolling;
    }
    return push;
}

}  // namespace granpipe
