// Convergence order of the integrators on a harmonic oscillator m x'' = -k x, driven
// through the Integrator interface: the test loop itself computes F = -k x into p.fx
// between predict and correct. The global error at a fixed time T against dt falls as
// dt^p; p is measured by a least-squares fit of log(error) on log(dt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "integrate/gear.hpp"
#include "integrate/velocity_verlet.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kOmega = 1.0;                       // rad/s (m = 1 kg equivalent: a = -omega^2 x)
constexpr double kT = 2.0 * std::numbers::pi * 2.3;  // 2.3 periods: x and v both non-zero

enum class Start { Exact, Engine };

/// Global error |x(T) - cos(omega T)| + |v(T) + omega sin(omega T)| / omega.
double global_error(const Integrator& integ, double dt, Start start) {
    Particles p = make_particles({{.x = 1.0, .y = 0.0}});
    p.mass[0] = 1.0;
    p.inv_mass[0] = 1.0;
    auto force = [&] {
        p.fx[0] = -kOmega * kOmega * p.x[0] * p.mass[0];
        p.fy[0] = 0.0;
        p.torque[0] = 0.0;
    };
    force();
    integ.initialise(p);
    if (start == Start::Exact) {
        // Exact Nordsieck history x^(k)(0) = omega^k cos^(k)(0) for Gear; Verlet ignores it.
        p.x3[0] = 0.0;
        p.x4[0] = std::pow(kOmega, 4);
        p.x5[0] = 0.0;
    }
    const long steps = std::lround(kT / dt);
    for (long n = 0; n < steps; ++n) {
        integ.predict(p);
        force();
        integ.correct(p);
    }
    const double t = static_cast<double>(steps) * dt;
    return std::fabs(p.x[0] - std::cos(kOmega * t)) +
           std::fabs(p.vx[0] + kOmega * std::sin(kOmega * t)) / kOmega;
}

template <typename Make>
double measured_order(Make make, const std::vector<double>& dts, Start start, const char* label) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (double dt : dts) {
        const auto integ = make(dt);
        const double e = global_error(*integ, dt, start);
        std::printf("[order %s] dt %.5f error %.3e\n", label, dt, e);
        const double lx = std::log(dt), ly = std::log(e);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double n = static_cast<double>(dts.size());
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    std::printf("[order %s] slope %.3f\n", label, slope);
    return slope;
}

const std::vector<double> kGearDts{0.2, 0.1, 0.05, 0.025};
const std::vector<double> kVerletDts{0.04, 0.02, 0.01, 0.005};

TEST(IntegratorOrder, GearPositionOnlySet) {
    const double slope = measured_order(
        [](double dt) {
            return std::make_unique<GearIntegrator>(dt, GearCoefficients::position_only());
        },
        kGearDts, Start::Exact, "gear 3/20");
    EXPECT_GT(slope, 5.0);
    EXPECT_LT(slope, 7.0);
}

TEST(IntegratorOrder, GearVelocityDependentSet) {
    const double slope =
        measured_order([](double dt) { return std::make_unique<GearIntegrator>(dt); }, kGearDts,
                       Start::Exact, "gear 3/16");
    EXPECT_GT(slope, 4.0);
    EXPECT_LT(slope, 6.0);
}

TEST(IntegratorOrder, GearWithEngineStart) {
    // GearIntegrator::initialise sets x3 = x4 = x5 = 0: measured, with a weak bound.
    const double slope =
        measured_order([](double dt) { return std::make_unique<GearIntegrator>(dt); }, kGearDts,
                       Start::Engine, "gear 3/16 engine start");
    const double slope20 = measured_order(
        [](double dt) {
            return std::make_unique<GearIntegrator>(dt, GearCoefficients::position_only());
        },
        kGearDts, Start::Engine, "gear 3/20 engine start");
    EXPECT_GT(slope, 3.0);
    EXPECT_GT(slope20, 3.0);
}

TEST(IntegratorOrder, VelocityVerletIsSecondOrder) {
    const double slope =
        measured_order([](double dt) { return std::make_unique<VelocityVerletIntegrator>(dt); },
                       kVerletDts, Start::Exact, "verlet");
    EXPECT_NEAR(slope, 2.0, 0.1);
}

TEST(IntegratorOrder, RotationIsIntegratedToo) {
    // A torsional oscillator I theta'' = -c theta through the 4-value Gear rotation:
    // converges (order >= 3) and Verlet's rotation is second order.
    auto error = [](const Integrator& integ, double dt) {
        Particles p = make_particles({{.x = 1.0}});
        p.inv_inertia[0] = 1.0;
        p.angle[0] = 1.0;
        auto torque = [&] {
            p.fx[0] = p.fy[0] = 0.0;
            p.torque[0] = -p.angle[0];
        };
        torque();
        integ.initialise(p);
        p.angle3[0] = 0.0;
        const long steps = std::lround(kT / dt);
        for (long n = 0; n < steps; ++n) {
            integ.predict(p);
            torque();
            integ.correct(p);
        }
        const double t = static_cast<double>(steps) * dt;
        return std::fabs(p.angle[0] - std::cos(t)) + std::fabs(p.omega[0] + std::sin(t));
    };
    const double g1 = error(GearIntegrator(0.05), 0.05), g2 = error(GearIntegrator(0.025), 0.025);
    const double v1 = error(VelocityVerletIntegrator(0.02), 0.02),
                 v2 = error(VelocityVerletIntegrator(0.01), 0.01);
    std::printf(
        "[order rotation] gear %.3e -> %.3e (slope %.2f), verlet %.3e -> %.3e (slope %.2f)\n", g1,
        g2, std::log2(g1 / g2), v1, v2, std::log2(v1 / v2));
    EXPECT_GT(std::log2(g1 / g2), 2.5);
    EXPECT_NEAR(std::log2(v1 / v2), 2.0, 0.15);
}

}  // namespace
}  // namespace granpipe::test
