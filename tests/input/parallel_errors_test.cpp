// No exception escapes an OpenMP region: what a thread throws is rethrown on the thread
// that opened the region. The engine's regions are driven into an allocation failure
// (operator new is replaced in this executable and fails on request), which used to call
// std::terminate (SIGABRT) from inside the region.
#include "core/parallel_errors.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "core/parallel_range.hpp"
#include "neighbor/counting_sort.hpp"
#include "setup/system_builder.hpp"

namespace {
// While set, every allocation made inside an OpenMP parallel region fails (those of the
// calling thread outside the regions succeed), whichever thread runs the work.
std::atomic<bool> g_fail_in_parallel{false};
}  // namespace

void* operator new(std::size_t n) {
    if (g_fail_in_parallel.load(std::memory_order_relaxed) && omp_in_parallel()) {
        throw std::bad_alloc();
    }
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
// Not inlined: GCC would otherwise see free() applied to the result of operator new at the
// call sites and report a mismatch (-Wmismatched-new-delete) that a replacement of both
// sides, as here, does not have.
[[gnu::noinline]] void operator delete(void* p) noexcept {
    std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace granpipe {
namespace {

/// Allocations inside parallel regions fail while this lives.
struct FailingParallelAllocations {
    FailingParallelAllocations() { g_fail_in_parallel = true; }
    ~FailingParallelAllocations() { g_fail_in_parallel = false; }
};

class ParallelErrorsTest : public ::testing::Test {
  protected:
    void SetUp() override { omp_set_num_threads(2); }
};

TEST_F(ParallelErrorsTest, TheFirstExceptionOfAnyThreadIsRethrownOnTheCaller) {
    ParallelErrors errors;
    std::atomic<int> ran{0};
#pragma omp parallel num_threads(2)
    {
        errors.run([&] { ++ran; });
#pragma omp barrier
        errors.run([&] {
            if (omp_get_thread_num() == 1) throw std::runtime_error("thread one failed");
        });
#pragma omp barrier
        errors.run([&] { ran += 100; });  // skipped by every thread once one failed
    }
    EXPECT_EQ(ran.load(), 2);
    EXPECT_TRUE(errors.failed());
    try {
        errors.rethrow_first();
        ADD_FAILURE() << "nothing rethrown";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "thread one failed");
    }
}

TEST_F(ParallelErrorsTest, NothingThrownNothingRethrown) {
    ParallelErrors errors;
#pragma omp parallel num_threads(2)
    errors.run([] {});
    EXPECT_FALSE(errors.failed());
    EXPECT_NO_THROW(errors.rethrow_first());
}

TEST_F(ParallelErrorsTest, ParallelRangeRethrowsTheBodysException) {
    const std::size_t n = 4 * kParallelMinElements;
    EXPECT_THROW(parallel_range(n,
                                [&](std::size_t b, std::size_t) {
                                    if (b > 0) throw std::invalid_argument("second chunk");
                                }),
                 std::invalid_argument);
}

TEST_F(ParallelErrorsTest, CountingSortRethrowsAKeyFunctionsException) {
    CountingSort sort;
    const std::size_t n = 4 * kParallelMinElements;
    EXPECT_THROW(sort.count(n, 4,
                            [&](std::size_t i) -> std::uint32_t {
                                if (i == n - 1) throw std::out_of_range("key");
                                return 0;
                            }),
                 std::out_of_range);
}

// A long pipe whose lists are built on two threads, in several chunks.
Config two_thread_pipe() {
    Config c;
    c.grains.count = 12000;
    c.pipe.length_m = 6.66 * 20;
    return c;
}

TEST_F(ParallelErrorsTest, AListThatCannotGrowIsABadAllocOnTheCaller) {
    const Config c = two_thread_pipe();
    Particles p = generate_particles(c);
    NeighborList lists(c.pipe.length_m, c.integration.skin_rel * c.grains.radius_m,
                       c.grains.radius_m);
    lists.setup_walls(p);
    // The chunks' pair lists start empty and grow inside the region that builds them.
    bool threw = false;
    {
        const FailingParallelAllocations fail;
        try {
            lists.rebuild(p);
        } catch (const std::bad_alloc&) {
            threw = true;
        }
    }
    EXPECT_TRUE(threw);
}

TEST_F(ParallelErrorsTest, AStepWhoseBuffersCannotGrowIsABadAllocOnTheCaller) {
    const Config c = two_thread_pipe();
    SimulationParams params = simulation_params(c);
    params.stepper = StepperChoice::Wavefront;
    Simulation sim(generate_particles(c), params);
    // The wavefront stepper's per-thread forecast buffers are first sized inside the
    // step's slab region.
    bool threw = false;
    {
        const FailingParallelAllocations fail;
        try {
            sim.advance(1);
        } catch (const std::bad_alloc&) {
            threw = true;
        }
    }
    EXPECT_TRUE(threw);
}

}  // namespace
}  // namespace granpipe
