// The contact law of docs/model.md ("Contact law, with signs") as pure functions over a
// contact frame. One law serves grain-grain, grain-wall-grain and grain-flat-wall
// contacts; only the frame (and m_eff) differs.
//
// Conventions (docs/conventions.md): n points from j to i; t = (-n_y, n_x);
// overlap xi = r_i + r_j - |d| > 0 in contact; v_n = (v_i - v_j).n (xi_dot = -v_n);
// slip v_t = (v_i - v_j).t - (a_i w_i + a_j w_j). Force on i: F_N n + F_S t, on j the
// opposite; torque on i: -a_i F_S, on j: -a_j F_S. The lever arm a is r (docs/model.md's
// default) or the distance to the contact point (ContactLaw::contact_point_arm).
#pragma once

#include <algorithm>
#include <cmath>

namespace granpipe {

/// Parameters of the law (docs/model.md, "Default parameters").
struct ContactLaw {
    double k_n = 1e5;           ///< Hertz constant (N/m^1.5)
    double gamma_n = 3e3;       ///< normal damping rate (1/s), multiplied by m_eff
    double gamma_s = 3e3;       ///< tangential damping rate (1/s), multiplied by m_eff
    double mu = 0.5;            ///< Coulomb coefficient
    bool clamp_normal = false;  ///< clamp F_N >= 0
    /// Lever arm of the tangential force. false (docs/model.md, the paper): r_i. true: the
    /// distance from the centre to the middle of the overlap, r_i - xi/2, which makes
    /// the total angular momentum (orbital + spin) exactly conserved in grain-grain
    /// contacts; the two differ by O(xi/R) ~ 0.5 %. The same arm enters the slip speed,
    /// so friction always dissipates.
    bool contact_point_arm = false;
};

/// What the law needs to know of one contact, in its own frame.
struct ContactFrame {
    double overlap;       ///< xi (m), > 0
    double normal_speed;  ///< v_n = (v_i - v_j).n (m/s); negative while approaching
    double slip_speed;    ///< v_t at the contact point (m/s)
    double m_eff;         ///< effective mass (kg)
};

/// Scalar forces in the contact frame: F = normal n + tangential t on grain i.
struct ContactForces {
    double normal;      ///< F_N (N), positive pushes i away from j
    double tangential;  ///< F_S (N)
};

/// Hertz elastic repulsion k_N xi^1.5 (N).
inline double hertz_elastic(double overlap, double k_n) {
    return k_n * overlap * std::sqrt(overlap);
}

/// Linear dashpot -gamma m_eff v (N), the seed's damping.
inline double viscous_damping(double gamma, double m_eff, double speed) {
    return -gamma * m_eff * speed;
}

/// Tangential force: viscous in the slip, capped by Coulomb at mu |F_N|, opposing slip:
/// F_S = -sign(v_t) min(gamma_S m_eff |v_t|, mu |F_N|).
inline double coulomb_capped_viscous(double gamma_s, double m_eff, double slip, double mu,
                                     double normal) {
    const double viscous = gamma_s * m_eff * std::fabs(slip);
    const double cap = mu * std::fabs(normal);
    return -std::copysign(std::min(viscous, cap), slip);
}

/// The full law: normal = Hertz + dashpot (optionally clamped), tangential capped.
inline ContactForces contact_forces(const ContactFrame& c, const ContactLaw& law) {
    double normal =
        hertz_elastic(c.overlap, law.k_n) + viscous_damping(law.gamma_n, c.m_eff, c.normal_speed);
    if (law.clamp_normal) normal = std::max(normal, 0.0);
    const double tangential =
        coulomb_capped_viscous(law.gamma_s, c.m_eff, c.slip_speed, law.mu, normal);
    return {normal, tangential};
}

/// Effective mass of two bodies (kg).
inline double effective_mass(double m_i, double m_j) {
    return m_i * m_j / (m_i + m_j);
}

}  // namespace granpipe
