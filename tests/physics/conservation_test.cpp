// Conservation laws of an isolated cluster (no gravity, no walls, far from the seam):
// linear momentum to round-off always; total angular momentum (orbital + spin) to
// round-off with the contact-point lever arm and velocity Verlet (whose drift and kick
// each conserve it exactly), with a measured O(xi/R) drift for docs/model.md's arm r_i; the
// energy of an elastic frictionless gas (kinetic + rotational + 2/5 k xi^2.5 per contact)
// within measured bounds for both integrators.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/random.hpp"
#include "engine/simulation.hpp"
#include "support/brute_force_contacts.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kLength = 10.0;  // the cluster sits at x = 5 m: nothing reaches the seam
constexpr double kXc = 5.0, kYc = 0.0;
constexpr double kR = 0.01;

/// 50 grains of radii in [0.8, 1.2] R, no overlap, packed in a disc of radius 8 R,
/// with random velocities, a converging flow (so they collide a lot) and random spins.
Particles cluster(std::uint64_t seed) {
    Random rng(seed);
    std::vector<GrainSpec> g;
    while (g.size() < 50) {
        const double r = rng.uniform(0.8, 1.2) * kR;
        const double x = kXc + rng.uniform(-8, 8) * kR, y = kYc + rng.uniform(-8, 8) * kR;
        if (std::hypot(x - kXc, y - kYc) > 8 * kR) continue;
        bool free = true;
        for (const GrainSpec& o : g)
            free = free && std::hypot(x - o.x, y - o.y) > r + o.radius + 1e-4;
        if (!free) continue;
        g.push_back({.x = x,
                     .y = y,
                     .vx = rng.uniform(-0.3, 0.3) - 5.0 * (x - kXc),
                     .vy = rng.uniform(-0.3, 0.3) - 5.0 * (y - kYc),
                     .omega = rng.uniform(-50, 50),
                     .radius = r});
    }
    return make_particles(g);
}

struct Invariants {
    double px, py;    // kg m/s
    double l_centre;  // orbital about (kXc, kYc) + spin, kg m^2/s
    double p_scale;   // sum m |v|
    double l_scale;   // sum m |x - c| |v| + I |w|
    double energy;    // J: kinetic + rotational + Hertz potential
};

Invariants invariants(const Particles& p, double k_n) {
    Invariants s{};
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        const double m = p.mass[i], inertia = 1.0 / p.inv_inertia[i];
        const double rx = unwrapped_x(p, i, kLength) - kXc, ry = p.y[i] - kYc;
        s.px += m * p.vx[i];
        s.py += m * p.vy[i];
        s.l_centre += m * (rx * p.vy[i] - ry * p.vx[i]) + inertia * p.omega[i];
        s.p_scale += m * std::hypot(p.vx[i], p.vy[i]);
        s.l_scale +=
            m * std::hypot(rx, ry) * std::hypot(p.vx[i], p.vy[i]) + inertia * std::fabs(p.omega[i]);
        s.energy += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                    0.5 * inertia * p.omega[i] * p.omega[i];
    }
    for (const ContactKey& c : brute_force_contacts(p, kLength)) {
        const std::size_t a = index_of(p, c.a), b = index_of(p, c.b);
        const double xi =
            p.radius[a] + p.radius[b] -
            std::hypot(unwrapped_x(p, a, kLength) - unwrapped_x(p, b, kLength), p.y[a] - p.y[b]);
        s.energy += 0.4 * k_n * std::pow(xi, 2.5);
    }
    return s;
}

struct Drift {
    double momentum = 0, angular = 0, energy = 0;  // max relative deviations
    int collisions = 0;                            // contacts that began during the run
};

Drift run(IntegratorKind kind, bool friction, bool damping, bool contact_point_arm, int steps,
          double dt = 1e-5) {
    SimulationParams params = bare_params(dt, kLength);
    params.integrator = kind;
    params.forces.law.gamma_n = damping ? 3e3 : 0.0;
    params.forces.law.gamma_s = friction ? 3e3 : 0.0;
    params.forces.law.mu = friction ? 0.5 : 0.0;
    params.forces.law.contact_point_arm = contact_point_arm;
    Simulation sim(cluster(42), params);
    const Invariants start = invariants(sim.particles(), params.forces.law.k_n);
    Drift d;
    std::set<ContactKey> touching;
    for (int n = 0; n < steps; ++n) {
        sim.advance(1);
        const Particles& p = sim.particles();
        const Invariants now = invariants(p, params.forces.law.k_n);
        d.momentum =
            std::max(d.momentum, std::hypot(now.px - start.px, now.py - start.py) / start.p_scale);
        d.angular = std::max(d.angular, std::fabs(now.l_centre - start.l_centre) / start.l_scale);
        d.energy = std::max(d.energy, std::fabs(now.energy - start.energy) / start.energy);
        std::set<ContactKey> next;
        for (const ContactKey& c : brute_force_contacts(p, kLength)) {
            next.insert(c);
            d.collisions += touching.count(c) == 0 ? 1 : 0;
        }
        touching.swap(next);
    }
    std::printf(
        "[conservation %s friction=%d damping=%d arm=%s] collisions %d, max rel drift: "
        "momentum %.2e angular %.2e energy %.2e\n",
        kind == IntegratorKind::Gear ? "gear" : "verlet", friction, damping,
        contact_point_arm ? "contact" : "r", d.collisions, d.momentum, d.angular, d.energy);
    return d;
}

constexpr int kSteps = 3000;

TEST(Conservation, LinearMomentumToRoundOff) {
    for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
        for (bool damping : {false, true}) {
            const Drift d = run(kind, true, damping, false, kSteps);
            EXPECT_GT(d.collisions, 100);
            EXPECT_LT(d.momentum, 1e-12);
        }
    }
}

TEST(Conservation, AngularMomentumExactWithContactPointArm) {
    for (bool damping : {false, true}) {
        const Drift d = run(IntegratorKind::VelocityVerlet, true, damping, true, kSteps);
        EXPECT_GT(d.collisions, 100);
        EXPECT_LT(d.angular, 1e-12);
        EXPECT_LT(d.momentum, 1e-12);
    }
}

TEST(Conservation, AngularMomentumDriftBounded) {
    // Gear is not exactly conservative for quadratic invariants (truncation error), and
    // docs/model.md's arm r_i breaks the exact torque balance by O(xi/R). Bounds: measured
    // values (docs/verification.md) times about 3.
    const Drift gear_cp = run(IntegratorKind::Gear, true, true, true, kSteps);
    const Drift gear_r = run(IntegratorKind::Gear, true, true, false, kSteps);
    const Drift verlet_r = run(IntegratorKind::VelocityVerlet, true, true, false, kSteps);
    // Measured: gear (either arm) 1.5e-5, verlet with arm r_i 2.7e-6.
    EXPECT_LT(gear_cp.angular, 5e-5);
    EXPECT_LT(gear_r.angular, 5e-5);
    EXPECT_LT(verlet_r.angular, 1e-5);
    EXPECT_GT(verlet_r.angular, 1e-9) << "arm r_i should not conserve L exactly";
}

TEST(Conservation, ElasticFrictionlessGasKeepsItsEnergy) {
    // At the paper's dt = 1e-5 s (about 20 steps per contact at these speeds) the
    // measured maximum relative deviations are 3.0e-4 (Gear) and 1.0e-3 (Verlet); at
    // dt / 4 over the same time they must shrink, Verlet like dt^2.
    const Drift gear = run(IntegratorKind::Gear, false, false, false, kSteps);
    const Drift verlet = run(IntegratorKind::VelocityVerlet, false, false, false, kSteps);
    EXPECT_GT(gear.collisions, 100);
    EXPECT_LT(gear.energy, 1e-3);
    EXPECT_LT(verlet.energy, 3e-3);
    EXPECT_LT(gear.angular, 1e-6);
    EXPECT_LT(verlet.angular, 1e-12);  // central forces: Verlet conserves L exactly
    const Drift gear_fine = run(IntegratorKind::Gear, false, false, false, 4 * kSteps, 2.5e-6);
    const Drift verlet_fine =
        run(IntegratorKind::VelocityVerlet, false, false, false, 4 * kSteps, 2.5e-6);
    EXPECT_LT(gear_fine.energy, gear.energy / 4.0);
    EXPECT_LT(verlet_fine.energy, verlet.energy / 10.0);
}

}  // namespace
}  // namespace granpipe::test
