// From two discs' state to the contact frame, and from contact forces back to Cartesian
// forces and torques. Shared by every contact loop (grain-grain, grain-wall).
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
inline PairFrame pair_frame(const DiscState& i, const DiscState& j, double dx, double dy,
                            double dist2, double m_eff, bool contact_point_arm) {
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

/// Cartesian force on i (on j: the opposite) and F_S: the torque on a side with lever
/// arm a is -a F_S.
struct CartesianForce {
    double fx, fy, tangential;
};

inline CartesianForce to_cartesian(const ContactForces& f, double nx, double ny) {
    return {f.normal * nx - f.tangential * ny, f.normal * ny + f.tangential * nx, f.tangential};
}

}  // namespace granpipe
