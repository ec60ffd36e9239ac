// Sliding to rolling on a flat frictional wall (LITERATURE.md): a grain launched with
// v_x = v0 and omega = 0 on the lower flat wall ends rolling at v0 / (1 + I/(m r^2)),
// 5/7 v0 for a sphere and 2/3 v0 for a disc, whatever the friction law; at the end
// v_x = -r omega, and rolling towards +x on the lower wall is clockwise (omega < 0).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

struct Rolled {
    double vx, omega, radius;
};

Rolled roll(double inertia_factor, IntegratorKind kind, bool contact_point_arm, double v0) {
    const double r = 0.01, g = 9.81, k = 1e5, dt = 1e-6;
    SimulationParams params = bare_params(dt, 10.0);
    params.integrator = kind;
    params.forces.gravity_y = -g;  // presses the grain into the lower wall
    params.forces.flat_walls = true;
    params.forces.flat_wall_lo = 0.0;
    params.forces.flat_wall_hi = 0.05;
    params.forces.law.contact_point_arm = contact_point_arm;
    // Start at the static overlap k xi^1.5 = m g, so the normal force is steady.
    const double m = sphere_mass(r);
    const double xi = std::pow(m * g / k, 2.0 / 3.0);
    Simulation sim(make_particles({{.x = 1.0,
                                    .y = r - xi,
                                    .vx = v0,
                                    .omega = 0.0,
                                    .radius = r,
                                    .inertia_factor = inertia_factor}}),
                   params);
    // Coulomb sliding lasts 2 v0 / (7 mu g) ~ 6 ms (sphere); run 30 ms.
    sim.advance(30000);
    const Particles& p = sim.particles();
    return {p.vx[0], p.omega[0], r};
}

void check(double inertia_factor, double expected_ratio, const char* label) {
    const double v0 = 0.1;
    for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
        const Rolled s = roll(inertia_factor, kind, false, v0);
        const double ratio = s.vx / v0;
        const double rolling = s.vx / (-s.radius * s.omega) - 1.0;
        std::printf(
            "[rolling %s %s] v/v0 %.6f (expected %.6f, rel %.2e), v/(-r w) - 1 = %.2e, omega "
            "%.4f\n",
            label, kind == IntegratorKind::Gear ? "gear" : "verlet", ratio, expected_ratio,
            ratio / expected_ratio - 1.0, rolling, s.omega);
        // Brief asks 0.5 %; measured ~1e-13 (m dv = F dt and I dw = -r F dt balance
        // exactly step by step), so hold it to 1e-6.
        EXPECT_LT(std::fabs(ratio / expected_ratio - 1.0), 1e-6);
        EXPECT_LT(std::fabs(rolling), 1e-6);
        EXPECT_LT(s.omega, 0.0) << "rolling towards +x on the lower wall is clockwise";
    }
}

TEST(SlidingToRolling, SphereEndsAtFiveSeventh) {
    check(kSphere, 5.0 / 7.0, "sphere");
}
TEST(SlidingToRolling, DiscEndsAtTwoThirds) {
    check(kDisc, 2.0 / 3.0, "disc");
}

TEST(SlidingToRolling, ContactPointArmRollsOnTheContactPoint) {
    // With the contact-point arm (r - xi) the final speed is v0 / (1 + I/(m a^2)), a
    // relative change of O(xi/r) ~ 1e-4 here, still within the 0.5 % tolerance.
    const double v0 = 0.1;
    const Rolled s = roll(kSphere, IntegratorKind::Gear, true, v0);
    EXPECT_LT(std::fabs(s.vx / v0 / (5.0 / 7.0) - 1.0), 5e-3);
    EXPECT_LT(s.omega, 0.0);
}

TEST(SlidingToRolling, MovingLeftSpinsCounterClockwise) {
    const Rolled s = roll(kSphere, IntegratorKind::Gear, false, -0.1);
    EXPECT_NEAR(s.vx / -0.1, 5.0 / 7.0, 5e-3 * 5.0 / 7.0);
    EXPECT_GT(s.omega, 0.0);
}

}  // namespace
}  // namespace granpipe::test
