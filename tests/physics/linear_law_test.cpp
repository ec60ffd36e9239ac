// The linear spring-dashpot law (docs/model.md, N2) in head-on collisions run by the
// engine, against the analytic oscillator N3: the overlap closes after t_c = pi/omega_d
// with restitution e = exp(-pi zeta/sqrt(1 - zeta^2)), whatever the impact speed. Set by a
// spring constant and a damping rate, or by (e, t_c) themselves through the scenario keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/simulation.hpp"
#include "setup/system_builder.hpp"
#include "support/contact_timing.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01;
constexpr double kLength = 1.0;
constexpr double kPi = std::numbers::pi;

enum class Partner { Grain, WallGrain, FlatWall };

const char* name(Partner p) {
    return p == Partner::Grain ? "grain" : p == Partner::WallGrain ? "wall grain" : "flat wall";
}

/// A head-on collision at relative speed v under `law`, dt = t_c_guess / steps.
Measured collide(Partner partner, const ContactLaw& law, double v, double t_c_guess,
                 IntegratorKind kind, int steps = 2000) {
    const double dt = t_c_guess / steps;
    SimulationParams params = bare_params(dt, kLength);
    params.integrator = kind;
    params.forces.law = law;
    const double gap = 20.0 * v * dt, xc = 0.5 * kLength, y = 0.02;
    const double rw = kR / 3.0;
    Particles p;
    if (partner == Partner::Grain) {
        p = make_particles({{.x = xc - kR - 0.5 * gap, .y = y, .vx = 0.5 * v},
                            {.x = xc + kR + 0.5 * gap, .y = y, .vx = -0.5 * v}});
    } else if (partner == Partner::WallGrain) {
        p = make_particles({{.x = xc - kR - rw - gap, .y = y, .vx = v}},
                           {{.x = xc, .y = y, .radius = rw}});
    } else {
        // Falling onto the lower flat wall y = 0.
        params.forces.flat_walls = true;
        params.forces.flat_wall_hi = 1.0;
        p = make_particles({{.x = xc, .y = kR + gap, .vy = -v}});
    }
    Simulation sim(std::move(p), params);
    auto state = [&](double& overlap, double& rel_speed) {
        const Particles& q = sim.particles();
        const std::size_t a = index_of(q, 0);
        if (partner == Partner::FlatWall) {
            overlap = kR - q.y[a];
            rel_speed = -q.vy[a];
            return;
        }
        double xb = xc, vb = 0.0, rb = rw;
        if (partner == Partner::Grain) {
            const std::size_t b = index_of(q, 1);
            xb = unwrapped_x(q, b, kLength);
            vb = q.vx[b];
            rb = kR;
        }
        overlap = kR + rb - (xb - unwrapped_x(q, a, kLength));
        rel_speed = q.vx[a] - vb;
    };
    return time_contact(sim, state, v, dt, 10 * steps);
}

/// N3 for m_eff xi'' = -k xi - gamma m_eff xi', written out independently of the engine.
struct Oscillator {
    double t_c, e;
};
Oscillator analytic(double k, double gamma, double m_eff) {
    const double omega0 = std::sqrt(k / m_eff);
    const double zeta = gamma / (2.0 * omega0);
    const double root = std::sqrt(1.0 - zeta * zeta);
    return {kPi / (omega0 * root), std::exp(-kPi * zeta / root)};
}

TEST(LinearLaw, SpringAndDashpotGiveTheAnalyticDurationAndRestitution) {
    // k = 1e3 N/m, gamma_N = 2e3 1/s: for two grains (m_eff = m/2) zeta ~ 0.046.
    ContactLaw law;
    law.normal_model = NormalModel::Linear;
    law.k_n_linear = 1e3;
    law.gamma_n = 2e3;
    law.gamma_s = 0.0;
    law.mu = 0.0;
    const double m = sphere_mass(kR);
    for (Partner partner : {Partner::Grain, Partner::WallGrain, Partner::FlatWall}) {
        const double m_eff = partner == Partner::Grain ? 0.5 * m : m;
        const Oscillator ref = analytic(law.k_n_linear, law.gamma_n, m_eff);
        for (double v : {0.01, 1.0}) {
            for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
                const Measured got = collide(partner, law, v, ref.t_c, kind);
                std::printf(
                    "[linear k %s v=%.2f %s] t_c %.6e (analytic %.6e, rel %.1e) e %.6f "
                    "(analytic %.6f, rel %.1e)\n",
                    name(partner), v, kind == IntegratorKind::Gear ? "gear" : "verlet",
                    got.duration, ref.t_c, got.duration / ref.t_c - 1.0, got.restitution, ref.e,
                    got.restitution / ref.e - 1.0);
                EXPECT_NEAR(got.duration / ref.t_c, 1.0, 1e-3) << name(partner) << " v=" << v;
                EXPECT_NEAR(got.restitution / ref.e, 1.0, 2e-3) << name(partner) << " v=" << v;
            }
        }
    }
}

TEST(LinearLaw, RestitutionAndContactTimeHoldForEveryContact) {
    // Scenario keys contact.restitution and contact.contact_time_s: the stiffness scales
    // with m_eff, so two grains, a grain on a wall grain and on a flat wall all give them.
    Config c;
    c.contact.normal_model = NormalModel::Linear;
    c.contact.restitution = 0.6;
    c.contact.contact_time_s = 1.5e-4;
    c.contact.mu = 0.0;
    const ContactLaw law = contact_law(c.contact, 1e-5);
    for (Partner partner : {Partner::Grain, Partner::WallGrain, Partner::FlatWall}) {
        for (double v : {0.02, 0.5, 3.0}) {
            const Measured got = collide(partner, law, v, 1.5e-4, IntegratorKind::Gear);
            std::printf(
                "[linear e,t_c %s v=%.2f] t_c %.6e (asked 1.5e-4, rel %.1e) e %.6f "
                "(asked 0.6, rel %.1e)\n",
                name(partner), v, got.duration, got.duration / 1.5e-4 - 1.0, got.restitution,
                got.restitution / 0.6 - 1.0);
            EXPECT_NEAR(got.duration / 1.5e-4, 1.0, 1e-3) << name(partner) << " v=" << v;
            EXPECT_NEAR(got.restitution / 0.6, 1.0, 1e-3) << name(partner) << " v=" << v;
        }
    }
}

}  // namespace
}  // namespace granpipe::test
