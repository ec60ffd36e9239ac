// Head-on collisions, grain-grain and grain-wall-grain, against the Hertz anchors of
// LITERATURE.md: the elastic duration t_c = 3.218065 (m_eff^2/(k^2 v))^(1/5), the
// restitution of a fine RK4 integration of m_eff xi'' = -k xi^1.5 - gamma m_eff xi'
// (clamped or not), and the published e(beta) table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "support/contact_timing.hpp"
#include "support/hertz_oracle.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01;      // grain radius (m)
constexpr double kK = 1e5;       // Hertz constant (N/m^1.5)
constexpr double kLength = 1.0;  // pipe length (m); the collision happens in the middle

enum class Partner { Grain, WallInfinite, WallDensity };

/// The mass in the dashpot, gamma m_eff v_n.
double m_eff_of(Partner partner) {
    const double m = sphere_mass(kR), mw = sphere_mass(kR / 3.0);
    switch (partner) {
        case Partner::Grain:
            return 0.5 * m;
        case Partner::WallInfinite:
            return m;
        case Partner::WallDensity:
            return m * mw / (m + mw);
    }
    return 0.0;
}

/// The inertial mass of the relative motion: the wall grain never moves, so a grain
/// hitting it has m_in = m_grain whatever the WallMass option (which only changes the
/// dashpot's m_eff).
double m_in_of(Partner partner) {
    return partner == Partner::Grain ? 0.5 * sphere_mass(kR) : sphere_mass(kR);
}

/// Runs one head-on collision at relative speed v with dt = t_c / steps_per_tc.
Measured collide(Partner partner, double v, double gamma, bool clamp, IntegratorKind kind,
                 int steps_per_tc = 2000) {
    const double dt = hertz_duration(m_in_of(partner), kK, v) / steps_per_tc;
    SimulationParams params = bare_params(dt, kLength);
    params.integrator = kind;
    params.forces.law = {
        .k_n = kK, .gamma_n = gamma, .gamma_s = 0.0, .mu = 0.0, .clamp_normal = clamp};
    params.forces.wall_mass_infinite = partner != Partner::WallDensity;
    const double gap = 20.0 * v * dt;
    const double xc = 0.5 * kLength, y = 0.02;
    Particles p;
    double r_partner;
    if (partner == Partner::Grain) {
        r_partner = kR;
        p = make_particles({{.x = xc - kR - 0.5 * gap, .y = y, .vx = 0.5 * v},
                            {.x = xc + kR + 0.5 * gap, .y = y, .vx = -0.5 * v}});
    } else {
        r_partner = kR / 3.0;
        p = make_particles({{.x = xc - kR - r_partner - gap, .y = y, .vx = v}},
                           {{.x = xc, .y = y, .radius = r_partner}});
    }
    Simulation sim(std::move(p), params);
    auto state = [&](double& overlap, double& rel_speed) {
        const Particles& q = sim.particles();
        const std::size_t a = index_of(q, 0);
        const double xa = unwrapped_x(q, a, kLength);
        double xb = xc, vb = 0.0;
        if (partner == Partner::Grain) {
            const std::size_t b = index_of(q, 1);
            xb = unwrapped_x(q, b, kLength);
            vb = q.vx[b];
        }
        overlap = kR + r_partner - (xb - xa);
        rel_speed = q.vx[a] - vb;
    };
    return time_contact(sim, state, v, dt, 10 * steps_per_tc);
}

const char* name(Partner p) {
    return p == Partner::Grain          ? "grain-grain"
           : p == Partner::WallInfinite ? "wall(inf)"
                                        : "wall(rho)";
}

TEST(HeadOnCollision, ElasticDurationMatchesHertz) {
    for (Partner partner : {Partner::Grain, Partner::WallInfinite, Partner::WallDensity}) {
        for (double v : {0.05, 0.3, 1.0, 3.0}) {
            for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
                const Measured m = collide(partner, v, 0.0, false, kind);
                const double tc = hertz_duration(m_in_of(partner), kK, v);
                const double err = m.duration / tc - 1.0;
                std::printf("[duration %s v=%.2f %s] t_c %.6e measured %.6e rel %.2e e %.8f\n",
                            name(partner), v, kind == IntegratorKind::Gear ? "gear" : "verlet", tc,
                            m.duration, err, m.restitution);
                EXPECT_LT(std::fabs(err), 5e-3) << name(partner) << " v=" << v;
                // Elastic: the rebound speed equals the impact speed.
                EXPECT_NEAR(m.restitution, 1.0, 1e-4) << name(partner) << " v=" << v;
            }
        }
    }
}

TEST(HeadOnCollision, WallMassOptionOnlyChangesTheDashpot) {
    // WallMass::Density gives m_eff = m m_w/(m + m_w) = m/28 for a wall grain of radius
    // R/3; the wall still never moves, so the elastic duration is t_c(m_grain) in both
    // cases while the damped collision is 28 times less damped.
    const double v = 1.0, gamma = 3e3;
    const Measured inf = collide(Partner::WallInfinite, v, 0.0, false, IntegratorKind::Gear);
    const Measured rho = collide(Partner::WallDensity, v, 0.0, false, IntegratorKind::Gear);
    EXPECT_NEAR(rho.duration / inf.duration, 1.0, 1e-6);
    const Measured inf_d = collide(Partner::WallInfinite, v, gamma, false, IntegratorKind::Gear);
    const Measured rho_d = collide(Partner::WallDensity, v, gamma, false, IntegratorKind::Gear);
    const HertzCollision ref_inf = integrate_hertz_collision(
        m_in_of(Partner::WallInfinite), m_eff_of(Partner::WallInfinite), kK, gamma, v, false);
    const HertzCollision ref_rho = integrate_hertz_collision(
        m_in_of(Partner::WallDensity), m_eff_of(Partner::WallDensity), kK, gamma, v, false);
    std::printf(
        "[wall mass] damped e: inf %.6f (rk4 %.6f), density %.6f (rk4 %.6f); durations %.6e %.6e\n",
        inf_d.restitution, ref_inf.restitution, rho_d.restitution, ref_rho.restitution,
        inf_d.duration, rho_d.duration);
    EXPECT_LT(std::fabs(inf_d.restitution / ref_inf.restitution - 1.0), 5e-3);
    EXPECT_LT(std::fabs(rho_d.restitution / ref_rho.restitution - 1.0), 5e-3);
    EXPECT_LT(std::fabs(rho_d.duration / ref_rho.duration - 1.0), 5e-3);
    EXPECT_GT(rho_d.restitution, inf_d.restitution + 0.2);
}

TEST(HeadOnCollision, DampedRestitutionMatchesFineIntegration) {
    for (Partner partner : {Partner::Grain, Partner::WallInfinite, Partner::WallDensity}) {
        for (bool clamp : {false, true}) {
            for (double v : {0.05, 0.3, 1.0, 3.0}) {
                const double gamma = 3e3;
                const Measured m = collide(partner, v, gamma, clamp, IntegratorKind::Gear);
                const HertzCollision ref = integrate_hertz_collision(
                    m_in_of(partner), m_eff_of(partner), kK, gamma, v, clamp);
                const double err = m.restitution / ref.restitution - 1.0;
                const double beta = restitution_beta(gamma * m_eff_of(partner) / m_in_of(partner),
                                                     m_in_of(partner), kK, v);
                std::printf(
                    "[restitution %s clamp=%d v=%.2f beta=%.4f] rk4 %.6f engine %.6f rel %.2e"
                    " | duration rk4 %.6e engine %.6e\n",
                    name(partner), clamp, v, beta, ref.restitution, m.restitution, err,
                    ref.duration, m.duration);
                EXPECT_LT(std::fabs(err), 5e-3)
                    << name(partner) << " clamp=" << clamp << " v=" << v;
                EXPECT_LT(std::fabs(m.duration / ref.duration - 1.0), 5e-3);
            }
        }
    }
}

TEST(HeadOnCollision, SlowImpactsAreMoreInelastic) {
    // docs/model.md: restitution falls as the impact speed falls (beta grows as v^(-1/5)).
    double previous = 0.0;
    for (double v : {0.03, 0.1, 0.3, 1.0, 3.0}) {
        const Measured m = collide(Partner::Grain, v, 3e3, false, IntegratorKind::Gear);
        EXPECT_GT(m.restitution, previous) << "v=" << v;
        previous = m.restitution;
    }
}

TEST(HeadOnCollision, RestitutionTableOfLiterature) {
    // LITERATURE.md e(beta): {beta, unclamped, clamped}.
    const double table[][3] = {{0.01, 0.9822, 0.9825},
                               {0.1, 0.8333, 0.8449},
                               {0.3, 0.5625, 0.6207},
                               {0.5, 0.3569, 0.4680}};
    const double v = 1.0, m_eff = m_eff_of(Partner::Grain);
    const double T = std::pow(m_eff / kK, 0.4) * std::pow(v, -0.2);
    for (const auto& row : table) {
        const double gamma = row[0] / T;
        for (int clamp = 0; clamp < 2; ++clamp) {
            const double expected = row[1 + clamp];
            const HertzCollision ref =
                integrate_hertz_collision(m_eff, m_eff, kK, gamma, v, clamp != 0);
            const Measured m = collide(Partner::Grain, v, gamma, clamp != 0, IntegratorKind::Gear);
            std::printf("[table beta=%.2f clamp=%d] table %.4f rk4 %.6f engine %.6f\n", row[0],
                        clamp, expected, ref.restitution, m.restitution);
            EXPECT_NEAR(ref.restitution, expected, 6e-5) << "oracle vs table, beta=" << row[0];
            EXPECT_LT(std::fabs(m.restitution / expected - 1.0), 5e-3) << "beta=" << row[0];
        }
    }
}

}  // namespace
}  // namespace granpipe::test
