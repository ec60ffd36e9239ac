// HealthCheck: a healthy run passes; each kind of blow-up (a non-finite value, a grain
// outside the pipe, coincident grains, energy from nowhere) is named with its step,
// grain and quantity; a runaway grain ends a call of advance() early.
#include "run/health_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {
namespace {

Config small_pipe() {
    Config c;
    c.grains.count = 100;
    c.pipe.length_m = 1.2;
    return c;
}

/// The message of the BlowUpError the check throws ("" if none).
std::string blow_up(const HealthCheck& health, const Simulation& sim) {
    try {
        health.check(sim);
    } catch (const BlowUpError& e) {
        return e.what();
    }
    return "";
}

/// Index of the grain with this id.
std::size_t index_of(const Particles& p, std::uint32_t id) {
    for (std::size_t k = 0; k < p.n_grains; ++k)
        if (p.id[k] == id) return k;
    return p.n_grains;
}

void expect_contains(const std::string& text, const std::vector<std::string>& words) {
    for (const auto& w : words) EXPECT_NE(text.find(w), std::string::npos) << text;
}

class HealthCheckTest : public ::testing::Test {
  protected:
    HealthCheckTest()
        : config_(small_pipe()),
          sim_(make_simulation(config_)),
          health_(config_, HealthCheck(config_, {}).reference_of(sim_)) {}
    Config config_;
    Simulation sim_;
    HealthCheck health_;
};

TEST_F(HealthCheckTest, AFlowingPipeStaysHealthy) {
    for (int k = 0; k < 30; ++k) {
        sim_.advance(1000);
        ASSERT_EQ(blow_up(health_, sim_), "") << "step " << sim_.step_count();
    }
    EXPECT_FALSE(sim_.ran_away());
}

TEST_F(HealthCheckTest, ANonFiniteValueNamesGrainAndQuantity) {
    sim_.advance(10);
    sim_.edit([](Particles& p) {
        p.vy[index_of(p, 42)] = std::nan("");
        p.omega[index_of(p, 57)] = INFINITY;
    });
    expect_contains(blow_up(health_, sim_), {"step 10", "grain 42", "vy = nan m/s"});
}

TEST_F(HealthCheckTest, AGrainOutsideThePipe) {
    sim_.edit([](Particles& p) { p.y[index_of(p, 7)] = -0.02; });
    expect_contains(blow_up(health_, sim_),
                    {"step 0", "grain 7", "y = -0.02 m", "outside the pipe"});
    sim_.edit([](Particles& p) {
        p.y[index_of(p, 7)] = 0.02;
        p.x[index_of(p, 9)] = 1e300;
    });
    expect_contains(blow_up(health_, sim_), {"grain 9", "x = 1e+300 m", "outside the pipe"});
}

TEST_F(HealthCheckTest, CoincidentGrainsOverlapByTwoRadii) {
    sim_.reinitialise([](Particles& p) {  // lists at the new positions
        const std::size_t a = index_of(p, 3), b = index_of(p, 4);
        p.x[b] = p.x[a];
        p.y[b] = p.y[a];
    });
    expect_contains(blow_up(health_, sim_),
                    {"grain 3", "grain 4", "overlap", "2 times the smaller radius"});
}

TEST(HealthCheck, AGrainPressedIntoAFlatWall) {
    Config c = small_pipe();
    c.pipe.wall = WallKind::Flat;
    Simulation sim = make_simulation(c);
    const HealthCheck health(c, HealthCheck(c, {}).reference_of(sim));
    EXPECT_EQ(blow_up(health, sim), "");
    sim.edit([](Particles& p) {
        const std::size_t k = index_of(p, 5);
        p.y[k] = 0.3 * p.radius[k];  // 0.7 r into the lower wall
    });
    expect_contains(blow_up(health, sim), {"grain 5", "overlap with the flat wall", "0.7 times"});
}

TEST_F(HealthCheckTest, EnergyFromNowhere) {
    // Every grain ten times faster than gravity and the start could have made it.
    sim_.advance(100);
    sim_.edit([](Particles& p) {
        for (std::size_t k = 0; k < p.n_grains; ++k) {
            p.vx[k] *= 10.0;
            p.vy[k] *= 10.0;
        }
    });
    expect_contains(blow_up(health_, sim_),
                    {"step 100", "grain", "exceeds what the start and gravity"});
}

TEST_F(HealthCheckTest, TheEnergyBoundHoldsInFreeFall) {
    // No contacts at all: all kinetic energy is gravity's work, to round-off.
    Config c = small_pipe();
    c.grains.count = 1;
    c.grains.transverse_speed_m_s = 0.0;
    Simulation sim = make_simulation(c);
    const HealthCheck health(c, HealthCheck(c, {}).reference_of(sim));
    sim.advance(20000);  // 0.2 s, 0.2 m down the pipe
    EXPECT_EQ(blow_up(health, sim), "");
}

TEST_F(HealthCheckTest, ARunawayGrainEndsTheCallEarly) {
    sim_.watch_runaway(health_.runaway_displacement_m());
    sim_.advance(5);
    EXPECT_FALSE(sim_.ran_away());
    sim_.edit([](Particles& p) {
        p.vy[index_of(p, 11)] = 1e5;  // 1 m per step, twenty times the pipe's width
    });
    sim_.advance(1000);
    EXPECT_TRUE(sim_.ran_away());
    EXPECT_LT(sim_.step_count(), 5 + 5);
    expect_contains(blow_up(health_, sim_), {"grain 11", "outside the pipe"});
}

}  // namespace
}  // namespace granpipe
