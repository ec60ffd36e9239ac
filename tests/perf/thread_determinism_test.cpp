// Determinism across thread counts (docs/performance.md): the final state of a run, hashed
// bit for bit, is the same for 1, 2 and 3 OpenMP threads. The system is large enough that
// every parallel loop of the step actually runs in parallel, and long enough to cross
// several neighbour-list rebuilds and periodic wraps.
#include <gtest/gtest.h>
#include <omp.h>

#include "setup/system_builder.hpp"
#include "state_hash.hpp"

namespace granpipe {
namespace {

Config wide_config() {
    Config c;
    c.grains.count = 12000;                            // 20 x the paper's 600
    c.pipe.length_m = 6.66 * 10;                       // 10 x longer ...
    c.pipe.width_m = 0.05 * 2 - c.pipe.wall_radius_m;  // ... and twice the free width
    c.grains.distribution = RadiusDistribution::Gaussian;
    c.grains.transverse_speed_m_s = 0.3;  // many collisions from the start
    return c;
}

std::uint64_t run_with_threads(int threads, std::int64_t* rebuilds) {
    omp_set_num_threads(threads);
    Simulation sim = make_simulation(wide_config());
    sim.advance(1000);
    *rebuilds = sim.neighbors().rebuilds();
    return test::state_hash(sim.particles());
}

TEST(ThreadDeterminism, SameStateForOneTwoThreeThreads) {
    const int saved = omp_get_max_threads();
    std::int64_t rebuilds1 = 0, rebuilds2 = 0, rebuilds3 = 0;
    const std::uint64_t h1 = run_with_threads(1, &rebuilds1);
    const std::uint64_t h2 = run_with_threads(2, &rebuilds2);
    const std::uint64_t h3 = run_with_threads(3, &rebuilds3);
    omp_set_num_threads(saved);
    EXPECT_GT(rebuilds1, 2) << "the run should cross several list rebuilds";
    EXPECT_EQ(rebuilds1, rebuilds2);
    EXPECT_EQ(rebuilds1, rebuilds3);
    EXPECT_EQ(h1, h2) << "1 vs 2 threads";
    EXPECT_EQ(h1, h3) << "1 vs 3 threads";
}

}  // namespace
}  // namespace granpipe
