// The step loop allocates nothing: a step that does not rebuild the lists makes no call
// to operator new, on one thread and on two, for the paper's system (one slab) and for a
// long pipe of several slabs (the slab sweep). Rebuilds reuse their capacity too, but may
// still grow it when the lists reach a new largest size, so they are not counted.
// Global operator new is replaced in this executable only (under ASan too: it calls malloc,
// which ASan checks).
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "setup/system_builder.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
// Inlined into a `delete` of what the replaced operator new returned, GCC takes the free()
// for a mismatch (-Wmismatched-new-delete at -O1); both come from malloc here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
#pragma GCC diagnostic pop

namespace granpipe {
namespace {

/// Steps `steps` times after `warmup` steps; returns the allocations made by steps that did
/// not rebuild, and counts those steps in *plain.
long allocations_outside_rebuilds(Simulation& sim, int warmup, int steps, int* plain) {
    sim.advance(warmup);
    long total = 0;
    *plain = 0;
    for (int s = 0; s < steps; ++s) {
        const std::int64_t rebuilds = sim.neighbors().rebuilds();
        const long before = g_allocations.load();
        sim.advance(1);
        const long made = g_allocations.load() - before;
        if (sim.neighbors().rebuilds() == rebuilds) {
            total += made;
            ++*plain;
        }
    }
    return total;
}

Config long_pipe() {
    Config c;
    c.grains.count = 12000;  // 5 slabs
    c.pipe.length_m = 6.66 * 20;
    c.grains.transverse_speed_m_s = 0.5;
    return c;
}

TEST(NoAllocation, StepsWithoutRebuildAllocateNothing) {
    const int saved = omp_get_max_threads();
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        for (const Config& c : {Config{}, long_pipe()}) {
            Simulation sim = make_simulation(c);
            int plain = 0;
            const long made = allocations_outside_rebuilds(sim, 300, 600, &plain);
            EXPECT_GT(plain, 300) << "most steps should not rebuild";
            EXPECT_EQ(made, 0) << threads << " thread(s), " << c.grains.count << " grains";
        }
    }
    omp_set_num_threads(saved);
}

TEST(NoAllocation, WavefrontBlocksAllocateNothing) {
    // Calls of many steps run as wavefront blocks (engine/wavefront.hpp): after the first
    // blocks have sized their buffers, a call without a rebuild allocates nothing.
    const int saved = omp_get_max_threads();
    Config c = long_pipe();
    c.grains.count = 40000;  // 19 slabs: blocks on one thread and on two
    c.pipe.length_m = 6.66 * 67;
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation sim = make_simulation(c);
        for (int k = 0; k < 10; ++k) sim.advance(40);
        std::int64_t counted_blocks = 0;
        int counted_calls = 0;
        for (int k = 0; k < 40; ++k) {
            const std::int64_t rebuilds = sim.neighbors().rebuilds();
            const std::int64_t blocks = sim.sweep_stats().blocks;
            const long before = g_allocations.load();
            sim.advance(40);  // blocks of up to 16 steps: at least two per call
            const long made = g_allocations.load() - before;
            if (sim.neighbors().rebuilds() != rebuilds) continue;
            EXPECT_EQ(made, 0) << threads << " thread(s), call " << k;
            counted_blocks += sim.sweep_stats().blocks - blocks;
            ++counted_calls;
        }
        EXPECT_GT(counted_calls, 10) << "many calls should not rebuild";
        EXPECT_GE(counted_blocks, 2 * counted_calls) << "the calls should run as blocks";
    }
    omp_set_num_threads(saved);
}

}  // namespace
}  // namespace granpipe
