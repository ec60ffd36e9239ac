// Determinism is a feature (STYLE.md): one Config gives one run, bit for bit; another
// seed gives another run.
#include <gtest/gtest.h>

#include <cstring>

#include "setup/system_builder.hpp"

namespace granpipe::test {
namespace {

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool identical(const Particles& a, const Particles& b) {
    return a.n_grains == b.n_grains && a.n_walls == b.n_walls && same_bits(a.x, b.x) &&
           same_bits(a.y, b.y) && same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy) &&
           same_bits(a.omega, b.omega) && same_bits(a.fx, b.fx) && same_bits(a.fy, b.fy) &&
           same_bits(a.torque, b.torque) && same_bits(a.radius, b.radius) &&
           same_bits(a.ax, b.ax) && same_bits(a.x3, b.x3) && same_bits(a.x5, b.x5) &&
           same_bits(a.angle, b.angle) && same_bits(a.id, b.id) && same_bits(a.image, b.image);
}

constexpr int kSteps = 5000;

TEST(Determinism, SameConfigGivesBitIdenticalRuns) {
    for (IntegratorKind kind : {IntegratorKind::Gear, IntegratorKind::VelocityVerlet}) {
        Config c;
        c.integration.integrator = kind;
        Simulation a = make_simulation(c);
        Simulation b = make_simulation(c);
        ASSERT_TRUE(identical(a.particles(), b.particles()));
        a.advance(kSteps);
        b.advance(kSteps);
        EXPECT_TRUE(identical(a.particles(), b.particles()));
        EXPECT_EQ(a.neighbors().rebuilds(), b.neighbors().rebuilds());
    }
}

TEST(Determinism, DifferentSeedGivesDifferentRun) {
    Config c;
    Simulation a = make_simulation(c);
    c.scenario.seed = 2;
    Simulation b = make_simulation(c);
    a.advance(kSteps);
    b.advance(kSteps);
    EXPECT_FALSE(same_bits(a.particles().x, b.particles().x));
    EXPECT_FALSE(same_bits(a.particles().vy, b.particles().vy));
}

}  // namespace
}  // namespace granpipe::test
