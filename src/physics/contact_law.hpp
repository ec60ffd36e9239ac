// The contact law of docs/model.md ("Contact law, with signs" and "Contact laws beside
// the paper's"), composed of the parts of physics/contact_models.hpp: a normal elastic
// part, the dashpot, a tangential part and a rolling part. One law serves grain-grain,
// grain-wall-grain and grain-flat-wall contacts; only the frame (and m_eff) differs.
//
// ContactLaw is the run's choice of parts and their parameters (plain data, from the
// scenario). with_contact_law() turns it, once per force evaluation, into a ComposedLaw
// value type and calls a generic function with it: the pair loops are instantiated for
// each composition, and never ask per pair which part is active.
//
// Conventions (docs/model.md): n points from j to i; t = (-n_y, n_x); overlap
// xi = r_i + r_j - |d| > 0 in contact; v_n = (v_i - v_j).n (xi_dot = -v_n);
// slip v_t = (v_i - v_j).t - (a_i w_i + a_j w_j). Force on i: F_N n + F_S t, on j the
// opposite; torque on i: -a_i F_S + R_eff F_r, on j: -a_j F_S - R_eff F_r. The lever arm
// a is r (docs/model.md's default) or the distance to the contact point
// (ContactLaw::contact_point_arm).
#pragma once

#include <algorithm>

#include "physics/contact_models.hpp"

namespace granpipe {

enum class NormalModel { Hertz, Linear };                      ///< N1, N2
enum class TangentialModel { ViscousCoulomb, SpringCoulomb };  ///< T1, T2
enum class RollingModel { None, SpringCoulomb };               ///< none, R1

/// The parts of the law and their parameters (docs/model.md; defaults: the paper's).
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
    NormalModel normal_model = NormalModel::Hertz;
    double k_n_linear = 0.0;    ///< (N2) k_lin (N/m)
    double k_n_per_mass = 0.0;  ///< (N2) k_m (1/s^2): stiffness per kg of m_eff
    TangentialModel tangential_model = TangentialModel::ViscousCoulomb;
    double k_t_ratio = 0.8;  ///< (T2) kappa = k_t / k(xi)
    RollingModel rolling_model = RollingModel::None;
    double k_roll = 0.0;      ///< (R1) N/m
    double gamma_roll = 0.0;  ///< (R1) 1/s, multiplied by m_eff
    double mu_roll = 0.0;     ///< (R1) cap mu_r |F_N| on F_r
    double dt_s = 1e-5;       ///< how far a history advances per force evaluation (the step)

    /// True when some part keeps per-contact history (docs/model.md, "Contact history").
    bool has_history() const {
        return tangential_model == TangentialModel::SpringCoulomb ||
               rolling_model != RollingModel::None;
    }
};

/// Scalar forces in the contact frame: F = normal n + tangential t on grain i, and the
/// rolling resistance, whose torque is R_eff F_r on i (R2).
struct ContactForces {
    double normal;         ///< F_N (N), positive pushes i away from j
    double tangential;     ///< F_S (N)
    double rolling = 0.0;  ///< F_r (N)
};

/// A law composed of its four parts; `forces` evaluates it for one contact and advances
/// the contact's history (docs/model.md, "Contact history": the tangential spring's
/// elongation s and the rolling displacement psi, both along t, in m) by dt_s (0: reads
/// it only). A part without history never touches its argument.
template <class Normal, class Tangential, class Rolling>
struct ComposedLaw {
    static constexpr bool kHistory = Tangential::kHistory || Rolling::kHistory;
    static constexpr bool kRolling = Rolling::kActive;

    Normal normal;
    NormalDashpot damping;
    Tangential tangential;
    Rolling rolling;
    bool clamp_normal;
    bool contact_point_arm;
    double dt_s;

    /// rolling_speed: v_r = R_eff (w_i - w_j) (m/s), read only when kRolling.
    [[gnu::always_inline]] ContactForces forces(const ContactFrame& c, double rolling_speed,
                                                double& spring_m, double& roll_m) const {
        double fn = normal.elastic(c.overlap, c.m_eff) + damping.force(c.m_eff, c.normal_speed);
        if (clamp_normal) fn = std::max(fn, 0.0);
        const double ft = tangential.force(c, fn, normal, spring_m, dt_s);
        return {fn, ft, rolling.force(rolling_speed, c.m_eff, fn, roll_m, dt_s)};
    }
};

/// The paper's law: Hertz, dashpot, viscous friction capped by Coulomb, no rolling.
using PaperLaw = ComposedLaw<HertzNormal, ViscousCoulomb, NoRolling>;

/// Calls f(law) with the ComposedLaw that `law` describes, its histories advancing by
/// dt_s per evaluation: the one switch between the run's choice and the pair loops.
template <class F>
void with_contact_law(const ContactLaw& law, double dt_s, F&& f) {
    auto compose = [&](auto normal, auto tangential, auto rolling) {
        using Law = ComposedLaw<decltype(normal), decltype(tangential), decltype(rolling)>;
        f(Law{normal, NormalDashpot{law.gamma_n}, tangential, rolling, law.clamp_normal,
              law.contact_point_arm, dt_s});
    };
    auto with_rolling = [&](auto normal, auto tangential) {
        if (law.rolling_model == RollingModel::SpringCoulomb) {
            compose(normal, tangential,
                    SpringCoulombRolling{law.k_roll, law.gamma_roll, law.mu_roll});
        } else {
            compose(normal, tangential, NoRolling{});
        }
    };
    auto with_tangential = [&](auto normal) {
        if (law.tangential_model == TangentialModel::SpringCoulomb) {
            with_rolling(normal, SpringCoulomb{law.gamma_s, law.mu, law.k_t_ratio});
        } else {
            with_rolling(normal, ViscousCoulomb{law.gamma_s, law.mu});
        }
    };
    if (law.normal_model == NormalModel::Linear) {
        with_tangential(LinearNormal{law.k_n_linear, law.k_n_per_mass});
    } else {
        with_tangential(HertzNormal{law.k_n});
    }
}

/// The paper's law with the parameters of `law` (its model choices are not read).
inline PaperLaw paper_law(const ContactLaw& law) {
    return {HertzNormal{law.k_n},
            NormalDashpot{law.gamma_n},
            ViscousCoulomb{law.gamma_s, law.mu},
            NoRolling{},
            law.clamp_normal,
            law.contact_point_arm,
            law.dt_s};
}

/// Effective mass of two bodies (kg).
inline double effective_mass(double m_i, double m_j) {
    return m_i * m_j / (m_i + m_j);
}

}  // namespace granpipe
