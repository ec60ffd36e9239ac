// Free fall of one grain (no walls, no contacts): both integrators must reproduce
// x(t) = x0 + v0 t + g t^2 / 2 and v(t) = v0 + g t to round-off, since the exact motion
// is a polynomial of degree 2 that Gear's Taylor predictor and Verlet both represent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

void check_free_fall(IntegratorKind kind) {
    const double g = 9.81, dt = 1e-5, length = 100.0;
    const double x0 = 1.0, y0 = 0.3, v0x = 0.25, v0y = -0.125;
    SimulationParams params = bare_params(dt, length);
    params.integrator = kind;
    params.forces.gravity_x = g;
    Simulation sim(make_particles({{.x = x0, .y = y0, .vx = v0x, .vy = v0y}}), params);
    const int steps = 10000;
    sim.advance(steps);
    const Particles& p = sim.particles();
    const long double t = static_cast<long double>(steps) * dt;
    const long double x_exact = x0 + v0x * t + 0.5L * g * t * t;
    const long double v_exact = v0x + g * t;
    const long double y_exact = y0 + v0y * t;
    const double x = unwrapped_x(p, 0, length);
    const double ex = std::fabs((x - x_exact) / x_exact);
    const double ev = std::fabs((p.vx[0] - v_exact) / v_exact);
    const double ey = std::fabs((p.y[0] - y_exact) / y_exact);
    std::printf("[free fall %s] rel error x %.3e v %.3e y %.3e vy %.3e\n",
                kind == IntegratorKind::Gear ? "gear" : "verlet", ex, ev, ey,
                std::fabs(p.vy[0] / v0y - 1.0));
    EXPECT_LT(ex, 1e-12);
    EXPECT_LT(ev, 1e-12);
    EXPECT_LT(ey, 1e-12);
    EXPECT_LT(std::fabs(p.vy[0] / v0y - 1.0), 1e-12);
    EXPECT_EQ(p.omega[0], 0.0);
}

TEST(FreeFall, GearIsExactToRoundOff) {
    check_free_fall(IntegratorKind::Gear);
}
TEST(FreeFall, VerletIsExactToRoundOff) {
    check_free_fall(IntegratorKind::VelocityVerlet);
}

}  // namespace
}  // namespace granpipe::test
