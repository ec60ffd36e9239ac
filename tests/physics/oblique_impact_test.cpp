// Oblique impacts of an elastic frictional sphere on a flat wall (docs/model.md, T2 and
// H1-H4), run by the engine over the whole range of impact angles, against the
// elastic-frictional theory of Maw, Barber & Fawcett (1976), in the normalised form of
// Thornton et al. (2013): with V_n the normal impact speed, u the tangential speed of the
// contact point, lambda = k_t xi / F_el (kappa for the linear law, 3/2 kappa for Hertz with
// Mindlin's stiffness) and K = I/(m r^2),
//   Psi = lambda u / (mu V_n),   chi = lambda (1 + 1/K).
// The spring stays below the Coulomb limit while it loads in step with the normal force,
// and the contact slides from the first instant when Psi_1 > 1. Sliding then lasts the
// whole contact when Psi_1 >= max(1, 2 chi - 1) (gross sliding), and then, exactly,
//   Psi_2 = Psi_1 - 2 chi.
// When chi = 1 the tangential oscillation of a sticking contact has the period of the
// normal one, the spring force stays proportional to the normal force, and the theory is
// closed for every angle: Psi_2 = -Psi_1 (stick throughout, the contact point's speed
// reversed) for Psi_1 <= 1, Psi_1 - 2 above. Elsewhere (chi != 1, small angles) the
// oracle is a fine integration of the same contact (t_c / 200,000 steps, kick-drift),
// written out here. The rebound spin follows from the impulse: w_2 r = (u_2 - u_1)/(1 + K).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "support/hertz_oracle.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01, kMu = 0.3, kK = kSphere, kVn = 0.1;

struct Impact {
    NormalModel normal;
    double kappa;
    double stiffness;  // k_N (N/m^1.5) for Hertz, k (N/m) for linear
    /// lambda = k_t xi / F_el.
    double lambda() const { return normal == NormalModel::Hertz ? 1.5 * kappa : kappa; }
    double chi() const { return lambda() * (1.0 + 1.0 / kK); }
    double duration(double m) const {
        return normal == NormalModel::Hertz ? hertz_duration(m, stiffness, kVn)
                                            : std::numbers::pi * std::sqrt(m / stiffness);
    }
};

struct Rebound {
    double psi2;  // lambda u_2 / (mu V_n)
    double spin;  // w_2 r / V_n
    double e_n;   // normal restitution
};

/// The engine: a sphere onto the lower flat wall at (u_1, -V_n), no spin, no gravity.
Rebound engine_impact(const Impact& c, double psi1, IntegratorKind kind) {
    const double m = sphere_mass(kR);
    const double t_c = c.duration(m);
    const double dt = t_c / 4000.0;
    SimulationParams params = bare_params(dt, 1.0);
    params.integrator = kind;
    params.forces.flat_walls = true;
    params.forces.flat_wall_hi = 1.0;
    ContactLaw& law = params.forces.law;
    law.normal_model = c.normal;
    law.k_n = c.stiffness;
    law.k_n_linear = c.stiffness;
    law.gamma_n = law.gamma_s = 0.0;
    law.mu = kMu;
    law.tangential_model = TangentialModel::SpringCoulomb;
    law.k_t_ratio = c.kappa;
    const double u1 = psi1 * kMu * kVn / c.lambda();
    Simulation sim(make_particles({{.x = 0.5, .y = kR + 3.0 * kVn * dt, .vx = u1, .vy = -kVn}}),
                   params);
    bool touched = false;
    for (int n = 0; n < 40000; ++n) {
        sim.advance(1);
        const bool touching = sim.particles().y[0] < kR;
        touched = touched || touching;
        if (touched && !touching) break;
    }
    sim.advance(20);  // let the Gear history settle after the contact
    const Particles& p = sim.particles();
    const double u2 = p.vx[0] + kR * p.omega[0];
    return {c.lambda() * u2 / (kMu * kVn), p.omega[0] * kR / kVn, p.vy[0] / kVn};
}

/// The fine oracle: the same contact (spring along x elongating at the contact point's
/// speed, truncated at the Coulomb limit) integrated kick-drift with t_c / 200,000.
Rebound fine_impact(const Impact& c, double psi1) {
    const double m = sphere_mass(kR), inertia = kK * m * kR * kR;
    const double dt = c.duration(m) / 200000.0;
    const double u1 = psi1 * kMu * kVn / c.lambda();
    double y = kR, vy = -kVn, vx = u1, w = 0.0, s = 0.0;
    auto forces = [&](double& fn, double& fx) {
        const double xi = kR - y;
        if (xi <= 0.0) {
            fn = fx = s = 0.0;
            return;
        }
        const bool hertz = c.normal == NormalModel::Hertz;
        fn = hertz ? c.stiffness * std::pow(xi, 1.5) : c.stiffness * xi;
        const double k_t = c.kappa * (hertz ? 1.5 * c.stiffness * std::sqrt(xi) : c.stiffness);
        fx = -k_t * s;
        if (std::fabs(fx) > kMu * fn) {
            fx = std::copysign(kMu * fn, fx);
            s = -fx / k_t;
        }
    };
    double fn = 0.0, fx = 0.0;
    for (long n = 0; n < 100000000; ++n) {
        vy += 0.5 * dt * fn / m;
        vx += 0.5 * dt * fx / m;
        w += 0.5 * dt * kR * fx / inertia;
        y += dt * vy;
        if (y < kR) s += dt * (vx + kR * w);
        forces(fn, fx);
        vy += 0.5 * dt * fn / m;
        vx += 0.5 * dt * fx / m;
        w += 0.5 * dt * kR * fx / inertia;
        if (y > kR && vy > 0.0) break;
    }
    return {c.lambda() * (vx + kR * w) / (kMu * kVn), w * kR / kVn, vy / kVn};
}

/// Maw, Barber & Fawcett where the theory is closed; NaN elsewhere.
double theory_psi2(const Impact& c, double psi1) {
    const double chi = c.chi();
    if (psi1 >= std::max(1.0, 2.0 * chi - 1.0)) return psi1 - 2.0 * chi;
    if (std::fabs(chi - 1.0) < 1e-12) return -psi1;
    return std::nan("");
}

void sweep(const char* label, const Impact& c, const std::vector<double>& psi1s, double tol) {
    for (const double psi1 : psi1s) {
        const double theory = theory_psi2(c, psi1);
        const Rebound fine = fine_impact(c, psi1);
        const double oracle = std::isnan(theory) ? fine.psi2 : theory;
        const double angle = std::atan(psi1 * kMu / c.lambda()) * 180.0 / std::numbers::pi;
        for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
            const Rebound got = engine_impact(c, psi1, kind);
            // w_2 r / V_n = (u_2 - u_1) / ((1 + K) V_n), u in units of mu V_n / lambda.
            const double spin = (oracle - psi1) * kMu / c.lambda() / (1.0 + kK);
            std::printf(
                "[oblique %s %s] angle %5.2f deg psi1 %6.3f psi2 %8.4f (%s %8.4f, fine "
                "%8.4f) spin %8.4f (oracle %8.4f) e_n %.6f e_t %.4f\n",
                label, kind == IntegratorKind::Gear ? "gear" : "verlet", angle, psi1, got.psi2,
                std::isnan(theory) ? "fine" : "MBF", oracle, fine.psi2, got.spin, spin, got.e_n,
                -got.psi2 / psi1);
            EXPECT_NEAR(got.psi2, oracle, tol) << label << " psi1=" << psi1;
            EXPECT_NEAR(got.spin, spin, tol * kMu / c.lambda()) << label << " psi1=" << psi1;
            EXPECT_NEAR(got.e_n, 1.0, 1e-3);
            if (!std::isnan(theory)) {
                EXPECT_NEAR(fine.psi2, theory, 0.2 * tol);
            }
        }
    }
}

const std::vector<double> kAllAngles{0.05, 0.2, 0.5, 0.8, 0.95, 1.05, 1.5, 2.5, 5.0, 10.0, 40.0};

TEST(ObliqueImpact, LinearSpringInStepWithTheNormalOscillation) {
    // kappa = 2/7: chi = 1 for a sphere; angles from 1.7 to 89 degrees.
    sweep("linear chi=1", {NormalModel::Linear, 2.0 / 7.0, 1e3}, kAllAngles, 0.01);
}

TEST(ObliqueImpact, HertzMindlinInStepWithTheNormalOscillation) {
    // 3/2 kappa (1 + 1/K) = 1: kappa = 4/21.
    sweep("hertz chi=1", {NormalModel::Hertz, 4.0 / 21.0, 1e5}, kAllAngles, 0.01);
}

TEST(ObliqueImpact, HertzMindlinOfAnElasticSolid) {
    // kappa = 0.8 (Poisson's ratio 1/3): chi = 4.2, gross sliding from Psi_1 = 7.4; below,
    // the fine integration.
    sweep("hertz chi=4.2", {NormalModel::Hertz, 0.8, 1e5},
          {0.1, 0.5, 1.0, 2.0, 4.0, 7.0, 7.5, 10.0, 20.0, 60.0}, 0.02);
}

TEST(ObliqueImpact, LinearSpringSofterThanTheNormalOne) {
    // kappa = 0.1: chi = 0.35 < 1, gross sliding from Psi_1 = 1.
    sweep("linear chi=0.35", {NormalModel::Linear, 0.1, 1e3}, {0.1, 0.5, 0.9, 1.0, 1.5, 4.0, 20.0},
          0.01);
}

}  // namespace
}  // namespace granpipe::test
