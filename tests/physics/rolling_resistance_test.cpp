// Rolling resistance (docs/model.md, R1 and R2): a sphere rolling on the lower flat wall
// under its weight, with the rolling torque at its cap mu_r R_eff F_N (R_eff = r for a flat
// wall) and the tangential spring sticking, slows at the constant rate
//   a = mu_r g / (1 + I/(m r^2))
// (m a = f, I dw/dt = r f + mu_r r m g, v = -r w), and stays at rest once stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/simulation.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01, kG = 9.81, kMuRoll = 0.05, kV0 = 0.1, kDt = 5e-6;

Simulation rolling_sphere(IntegratorKind kind) {
    SimulationParams params = bare_params(kDt, 10.0);
    params.integrator = kind;
    params.forces.gravity_y = -kG;
    params.forces.flat_walls = true;
    params.forces.flat_wall_hi = 0.05;
    ContactLaw& law = params.forces.law;
    law.tangential_model = TangentialModel::SpringCoulomb;
    law.rolling_model = RollingModel::SpringCoulomb;
    law.k_roll = 100.0;
    law.gamma_roll = 1e3;
    law.mu_roll = kMuRoll;
    const double xi = std::pow(sphere_mass(kR) * kG / law.k_n, 2.0 / 3.0);  // static overlap
    return Simulation(
        make_particles({{.x = 1.0, .y = kR - xi, .vx = kV0, .omega = -kV0 / kR, .radius = kR}}),
        params);
}

TEST(RollingResistance, SlowsARollingSphereAtTheCappedRate) {
    const double expected = kMuRoll * kG / (1.0 + kSphere);
    for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
        Simulation sim = rolling_sphere(kind);
        sim.advance(2000);  // 10 ms: past the springs' first oscillations
        const double v1 = sim.particles().vx[0], t1 = sim.time_s();
        sim.advance(8000);
        const double v2 = sim.particles().vx[0], t2 = sim.time_s();
        const double a = (v1 - v2) / (t2 - t1);
        const Particles& p = sim.particles();
        std::printf(
            "[rolling resistance %s] deceleration %.6f m/s^2 (expected %.6f, rel %.1e), "
            "v/(-r w) - 1 = %.1e\n",
            kind == IntegratorKind::Gear ? "gear" : "verlet", a, expected, a / expected - 1.0,
            p.vx[0] / (-kR * p.omega[0]) - 1.0);
        EXPECT_NEAR(a / expected, 1.0, 5e-3);
        EXPECT_NEAR(p.vx[0] / (-kR * p.omega[0]), 1.0, 1e-3) << "it rolls, it does not slide";
    }
}

TEST(RollingResistance, AStoppedSphereStaysAtRest) {
    Simulation sim = rolling_sphere(IntegratorKind::Gear);
    const double t_stop = kV0 / (kMuRoll * kG / (1.0 + kSphere));
    sim.advance(static_cast<std::int64_t>(1.5 * t_stop / kDt));
    const Particles& p = sim.particles();
    std::printf("[rolling resistance stop] after 1.5 t_stop: v %.3e m/s, w %.3e rad/s\n", p.vx[0],
                p.omega[0]);
    EXPECT_LT(std::fabs(p.vx[0]), 1e-4 * kV0);
    EXPECT_LT(std::fabs(p.omega[0]) * kR, 1e-4 * kV0);
}

TEST(RollingResistance, WithoutItTheSphereRollsOn) {
    SimulationParams params = bare_params(kDt, 10.0);
    params.forces.gravity_y = -kG;
    params.forces.flat_walls = true;
    params.forces.flat_wall_hi = 0.05;
    params.forces.law.tangential_model = TangentialModel::SpringCoulomb;
    const double xi = std::pow(sphere_mass(kR) * kG / params.forces.law.k_n, 2.0 / 3.0);
    Simulation sim(
        make_particles({{.x = 1.0, .y = kR - xi, .vx = kV0, .omega = -kV0 / kR, .radius = kR}}),
        params);
    sim.advance(10000);
    EXPECT_NEAR(sim.particles().vx[0], kV0, 1e-6 * kV0);
}

}  // namespace
}  // namespace granpipe::test
