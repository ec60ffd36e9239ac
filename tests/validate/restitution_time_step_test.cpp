// How well the paper's time step resolves a collision: the restitution of head-on
// collisions (Hertz spring and dashpot, gamma_N = 3e3 1/s, R = 1 cm, k = 1e5, Gear)
// against the fine RK4 integration of tests/physics/support/hertz_oracle.hpp, at the
// paper's dt = 1e-5 s (a contact lasts 17-23 steps at 1 m/s) and at dt = t_c / 2000 (the
// resolution of tests/physics/collision_test), for impacts at ten (three) phases of a step:
// where the contact starts between two steps changes what the integrator sees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "physics/support/hertz_oracle.hpp"
#include "physics/support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01, kK = 1e5, kGamma = 3e3, kLength = 1.0;

/// Restitution of one head-on collision at relative speed v, time step dt, the contact
/// starting a fraction `phase` of a step after a step (grain-grain, or a grain on a fixed
/// wall grain of radius R/3 with infinite wall mass).
double restitution(bool wall, double v, double dt, double phase) {
    SimulationParams params = bare_params(dt, kLength);
    params.forces.law = {
        .k_n = kK, .gamma_n = kGamma, .gamma_s = 0.0, .mu = 0.0, .clamp_normal = false};
    params.forces.wall_mass_infinite = true;
    const double gap = (20.0 + phase) * v * dt, xc = 0.5 * kLength, y = 0.02;
    Particles p = wall ? make_particles({{.x = xc - kR - kR / 3.0 - gap, .y = y, .vx = v}},
                                        {{.x = xc, .y = y, .radius = kR / 3.0}})
                       : make_particles({{.x = xc - kR - 0.5 * gap, .y = y, .vx = 0.5 * v},
                                         {.x = xc + kR + 0.5 * gap, .y = y, .vx = -0.5 * v}});
    Simulation sim(std::move(p), params);
    // The approach (20 steps), the contact (t_c), then 100 steps for the Gear history.
    const double m_in = wall ? sphere_mass(kR) : 0.5 * sphere_mass(kR);
    sim.advance(static_cast<std::int64_t>(std::ceil(2.0 * hertz_duration(m_in, kK, v) / dt)) + 120);
    const Particles& q = sim.particles();
    const std::size_t a = index_of(q, 0);
    const double vb = wall ? 0.0 : q.vx[index_of(q, 1)];
    return (vb - q.vx[a]) / v;
}

struct ErrorRange {
    double min = 1.0, max = 0.0;
};

/// |e / e_RK4 - 1| over `phases` phases of the step, for the given speed and partner.
ErrorRange relative_errors(bool wall, double v, double dt, int phases) {
    const double m = sphere_mass(kR);
    const double m_in = wall ? m : 0.5 * m;
    const double e_ref = integrate_hertz_collision(m_in, m_in, kK, kGamma, v, false).restitution;
    ErrorRange r;
    for (int k = 0; k < phases; ++k) {
        const double phase = static_cast<double>(k) / phases;
        const double err = std::fabs(restitution(wall, v, dt, phase) / e_ref - 1.0);
        r.min = std::min(r.min, err);
        r.max = std::max(r.max, err);
    }
    return r;
}

TEST(RestitutionAtThePapersTimeStep, PhaseDependentErrorOfOneToTwoPercent) {
    ErrorRange all_paper, all_fine;
    for (bool wall : {false, true}) {
        for (double v : {0.3, 1.0, 3.0}) {
            const double m_in = wall ? sphere_mass(kR) : 0.5 * sphere_mass(kR);
            const double t_c = hertz_duration(m_in, kK, v);
            const ErrorRange paper = relative_errors(wall, v, 1e-5, 10);
            const ErrorRange fine = relative_errors(wall, v, t_c / 2000.0, 3);
            std::printf(
                "[%s v=%.1f m/s] t_c = %.1f steps of 1e-5 s: |e/e_rk4 - 1| %.2e-%.2e; at "
                "t_c/2000: %.2e-%.2e\n",
                wall ? "wall grain" : "grain-grain", v, t_c / 1e-5, paper.min, paper.max, fine.min,
                fine.max);
            all_paper.min = std::min(all_paper.min, paper.min);
            all_paper.max = std::max(all_paper.max, paper.max);
            all_fine.max = std::max(all_fine.max, fine.max);
        }
    }
    std::printf("paper's dt: %.2e to %.2e; dt = t_c/2000: below %.2e\n", all_paper.min,
                all_paper.max, all_fine.max);
    EXPECT_LT(all_fine.max, 1e-3);   // the README's "below 1e-3" holds at t_c / 2000 ...
    EXPECT_GT(all_paper.max, 3e-3);  // ... and not at the paper's dt,
    EXPECT_LT(all_paper.max, 5e-2);  // where it is a few percent.
}

}  // namespace
}  // namespace granpipe::test
