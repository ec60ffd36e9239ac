// The parts a contact law is composed of (docs/model.md, "Contact laws beside the
// paper's"): a normal elastic part, the dashpot, a tangential part and a rolling part,
// each a small value type holding its own parameters. physics/contact_law.hpp composes
// them; the tags (N1, T2, H3, ...) are those of docs/model.md.
//
// Contract of each kind of part:
//   normal:     elastic(xi, m_eff) -> F_el (N); stiffness(xi, m_eff) -> dF_el/dxi (N/m)
//   tangential: force(frame, F_N, normal, s, dt) -> F_S (N); kHistory: reads/writes s (m)
//   rolling:    force(v_r, m_eff, F_N, psi, dt) -> F_r (N); kActive, kHistory
// A part without history ignores its history argument; the kernel then never loads it.
#pragma once

#include <algorithm>
#include <cmath>

namespace granpipe {

/// What the law needs to know of one contact, in its own frame.
struct ContactFrame {
    double overlap;       ///< xi (m), > 0
    double normal_speed;  ///< v_n = (v_i - v_j).n (m/s); negative while approaching
    double slip_speed;    ///< v_t at the contact point (m/s)
    double m_eff;         ///< effective mass (kg)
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

/// One step of a spring-dashpot capped by Coulomb (T2, R1), for a spring of stiffness
/// k > 0 (N/m) whose end moves at `speed` (m/s), with dashpot coefficient `damping`
/// (kg/s) and cap (N): advances the elongation (H2), returns the force and truncates
/// the elongation when the force is capped (H3).
inline double spring_dashpot_slider(double& elongation_m, double speed, double dt_s, double k,
                                    double damping, double cap) {
    elongation_m += speed * dt_s;
    const double dashpot = damping * speed;
    const double trial = -k * elongation_m - dashpot;
    if (std::fabs(trial) <= cap) return trial;
    const double capped = std::copysign(cap, trial);
    elongation_m = -(capped + dashpot) / k;
    return capped;
}

// --- normal elastic parts ------------------------------------------------------------

/// (N1) F_el = k_N xi^(3/2).
struct HertzNormal {
    double k_n;  ///< N/m^1.5
    double elastic(double overlap, double /*m_eff*/) const { return hertz_elastic(overlap, k_n); }
    double stiffness(double overlap, double /*m_eff*/) const {
        return 1.5 * k_n * std::sqrt(overlap);
    }
};

/// (N2) F_el = k xi, k = k_lin + k_m m_eff.
struct LinearNormal {
    double k_lin;  ///< N/m
    double k_m;    ///< 1/s^2: stiffness per kg of m_eff (set from a restitution and a time)
    double spring(double m_eff) const { return k_lin + k_m * m_eff; }
    double elastic(double overlap, double m_eff) const { return spring(m_eff) * overlap; }
    double stiffness(double /*overlap*/, double m_eff) const { return spring(m_eff); }
};

/// (N2) The linear law whose every contact closes after t_c (s) with restitution e in
/// (0, 1] (docs/model.md, N3): its stiffness per kg of m_eff and its damping rate.
struct LinearFromRestitution {
    double k_m;      ///< 1/s^2
    double gamma_n;  ///< 1/s
};
inline LinearFromRestitution linear_from_restitution(double e, double t_c_s) {
    const double log_e = std::log(e);
    const double pi = 3.14159265358979323846;
    return {(pi * pi + log_e * log_e) / (t_c_s * t_c_s), -2.0 * log_e / t_c_s};
}

// --- damping -------------------------------------------------------------------------

/// (D) F_d = -gamma_N m_eff v_n.
struct NormalDashpot {
    double gamma_n;  ///< 1/s
    double force(double m_eff, double normal_speed) const {
        return viscous_damping(gamma_n, m_eff, normal_speed);
    }
};

// --- tangential parts ----------------------------------------------------------------

/// (T1) The paper's: viscous, capped by Coulomb; no history.
struct ViscousCoulomb {
    static constexpr bool kHistory = false;
    double gamma_s;  ///< 1/s, times m_eff
    double mu;
    template <class Normal>
    double force(const ContactFrame& c, double normal, const Normal& /*law*/, double& /*s*/,
                 double /*dt_s*/) const {
        return coulomb_capped_viscous(gamma_s, c.m_eff, c.slip_speed, mu, normal);
    }
};

/// (T2) Cundall-Strack: spring k_t = kappa k(xi) (Mindlin's with Hertz), dashpot, Coulomb
/// cap; the history s is the spring's elongation along t (H1-H4).
struct SpringCoulomb {
    static constexpr bool kHistory = true;
    double gamma_s;  ///< 1/s, times m_eff
    double mu;
    double k_t_ratio;  ///< kappa = k_t / k(xi)
    template <class Normal>
    double force(const ContactFrame& c, double normal, const Normal& law, double& s,
                 double dt_s) const {
        const double k_t = k_t_ratio * law.stiffness(c.overlap, c.m_eff);
        return spring_dashpot_slider(s, c.slip_speed, dt_s, k_t, gamma_s * c.m_eff,
                                     mu * std::fabs(normal));
    }
};

// --- rolling parts -------------------------------------------------------------------

/// The paper's: no rolling resistance.
struct NoRolling {
    static constexpr bool kActive = false;
    static constexpr bool kHistory = false;
    double force(double, double, double, double&, double) const { return 0.0; }
};

/// (R1) Spring-dashpot-slider on the rolling displacement psi; the torque is R_eff F_r
/// (R2).
struct SpringCoulombRolling {
    static constexpr bool kActive = true;
    static constexpr bool kHistory = true;
    double k_roll;      ///< N/m
    double gamma_roll;  ///< 1/s, times m_eff
    double mu_roll;
    double force(double rolling_speed, double m_eff, double normal, double& psi,
                 double dt_s) const {
        return spring_dashpot_slider(psi, rolling_speed, dt_s, k_roll, gamma_roll * m_eff,
                                     mu_roll * std::fabs(normal));
    }
};

}  // namespace granpipe
