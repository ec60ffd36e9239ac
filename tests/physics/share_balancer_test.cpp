// The shares of a wavefront block among threads of unequal speed
// (engine/share_balancer.hpp): equal at first, then cut so that each thread's tile takes
// about as long, whatever the speeds. That the bits do not depend on the shares is the
// wavefront test's (every schedule checked against the dependency rules, for many share
// layouts) and the step-sweep test's (1, 2 and 3 threads, shares balanced as they run).
#include "engine/share_balancer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "engine/wavefront.hpp"
#include "neighbor/slab_partition.hpp"

namespace granpipe {
namespace {

/// A ring of slabs of uneven grain counts (only grain_begin matters here).
SlabPartition uneven_partition(std::size_t slabs) {
    SlabPartition sp;
    sp.grain_begin.push_back(0);
    for (std::size_t s = 0; s < slabs; ++s) {
        sp.grain_begin.push_back(sp.grain_begin.back() + 900 +
                                 static_cast<std::uint32_t>((s * 37) % 250));
    }
    return sp;
}

std::vector<std::size_t> shares_of(ShareBalancer& b, const SlabPartition& sp) {
    const std::span<const std::size_t> first = b.share_out(sp);
    return {first.begin(), first.end()};
}

/// A block observed with the given tile times.
void observe_times(ShareBalancer& b, const SlabPartition& sp, std::size_t levels,
                   const std::vector<double>& seconds) {
    std::copy(seconds.begin(), seconds.end(), b.tile_seconds().begin());
    b.observe(sp, levels);
}

std::size_t end_of(const std::vector<std::size_t>& first, std::size_t k, std::size_t slabs) {
    return k + 1 < first.size() ? first[k + 1] : slabs;
}

TEST(ShareBalancer, StartsWithTheEqualSharesOfTheGrains) {
    const SlabPartition sp = uneven_partition(120);
    for (std::size_t n : {1u, 2u, 3u, 5u}) {
        ShareBalancer b;
        b.reset(n);
        const std::vector<std::size_t> first = shares_of(b, sp);
        for (std::size_t k = 0; k < n; ++k) {
            EXPECT_EQ(first[k], first_slab_of_share(sp, k, n)) << n << " shares, share " << k;
            EXPECT_DOUBLE_EQ(b.fractions()[k], 1.0 / static_cast<double>(n));
        }
    }
}

TEST(ShareBalancer, TileGrainsAreTheContactsOfTheShrinkingTile) {
    const SlabPartition sp = uneven_partition(40);
    for (std::size_t lo : {0u, 3u}) {
        for (std::size_t hi : {lo + 1, lo + 7, lo + 20}) {
            for (std::size_t levels : {1u, 4u, 11u}) {
                std::size_t expected = 0;  // brute force: every slab of every level
                for (std::size_t t = 0; t < levels; ++t) {
                    for (std::size_t s = lo; s < hi; ++s) {
                        if (s >= lo + t && s + t < hi) {
                            expected += sp.grain_begin[s + 1] - sp.grain_begin[s];
                        }
                    }
                }
                EXPECT_EQ(shrinking_tile_grains(sp, lo, hi, levels), expected)
                    << lo << ".." << hi << ", " << levels << " levels";
            }
        }
    }
}

/// Blocks of `levels` levels on threads of the given speeds (grains per second): each
/// share's tile time is its tile's grains over its thread's speed. Returns the last
/// block's tile times.
std::vector<double> run_blocks(ShareBalancer& b, const SlabPartition& sp,
                               const std::vector<double>& speed, std::size_t levels, int blocks) {
    std::vector<double> seconds(speed.size());
    for (int i = 0; i < blocks; ++i) {
        const std::vector<std::size_t> first = shares_of(b, sp);
        for (std::size_t k = 0; k < speed.size(); ++k) {
            seconds[k] = static_cast<double>(shrinking_tile_grains(
                             sp, first[k], end_of(first, k, sp.count()), levels)) /
                         speed[k];
        }
        observe_times(b, sp, levels, seconds);
    }
    return seconds;
}

TEST(ShareBalancer, EvensOutTheTilesOfThreadsOfUnequalSpeed) {
    const SlabPartition sp = uneven_partition(600);
    for (const std::vector<double>& speed :
         {std::vector<double>{1e8, 0.75e8}, std::vector<double>{1e8, 2e8, 0.5e8}}) {
        ShareBalancer b;
        b.reset(speed.size());
        const std::vector<double> equal = run_blocks(b, sp, speed, 16, 1);
        const std::vector<double> seconds = run_blocks(b, sp, speed, 16, 80);
        const auto [lo_eq, hi_eq] = std::minmax_element(equal.begin(), equal.end());
        const auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
        EXPECT_GT(*hi_eq / *lo_eq, 1.3) << "equal shares: the slow thread is behind";
        EXPECT_LT(*hi / *lo, 1.03) << "balanced: every tile takes about as long";
        // The grains follow the speeds.
        const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
        for (std::size_t k = 0; k < speed.size(); ++k) {
            EXPECT_NEAR(b.fractions()[k], speed[k] / total, 0.01) << "share " << k;
        }
    }
}

TEST(ShareBalancer, AStalledThreadKeepsAFloorAndBadTimesAreIgnored) {
    const SlabPartition sp = uneven_partition(600);
    ShareBalancer b;
    b.reset(2);
    run_blocks(b, sp, {1e8, 1e5}, 16, 60);
    EXPECT_NEAR(b.fractions()[1], ShareBalancer::kLeastOfEqual / 2.0, 1e-3);
    const std::vector<double> before(b.fractions().begin(), b.fractions().end());
    const std::vector<std::size_t> first = shares_of(b, sp);
    observe_times(b, sp, 16, {0.01, 0.0});
    observe_times(b, sp, 16, {1e-9, -1.0});
    EXPECT_EQ(std::vector<double>(b.fractions().begin(), b.fractions().end()), before);
    // A bad time for one share leaves the others' speeds alone too: the next good block
    // continues from where the last good one left off.
    ShareBalancer twin;
    twin.reset(2);
    run_blocks(twin, sp, {1e8, 1e5}, 16, 60);
    run_blocks(b, sp, {1e8, 2e5}, 16, 1);
    run_blocks(twin, sp, {1e8, 2e5}, 16, 1);
    EXPECT_EQ(std::vector<double>(b.fractions().begin(), b.fractions().end()),
              std::vector<double>(twin.fractions().begin(), twin.fractions().end()));
    EXPECT_GE(max_wavefront_levels(sp.count(), first), 16u) << "the floor keeps blocks possible";
}

}  // namespace
}  // namespace granpipe
