// reorder_grains moves every per-grain entry from order[k] to k, whatever the order: a
// full shuffle, the near-identity of a slab sort between rebuilds (only the positions the
// order changes are touched), the identity; walls stay where they are. Large enough for
// the parallel path, and checked on 1 and 2 threads.
#include "state/grain_order.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/parallel_range.hpp"
#include "core/random.hpp"

namespace granpipe {
namespace {

constexpr std::size_t kGrains = 3 * kParallelMinElements + 17;
constexpr std::size_t kWalls = 40;

/// A store whose every entry encodes its array and its grain: entry k of array a is
/// a * 1e7 + k (walls: their own values), id k, image -k.
Particles labelled() {
    Particles p;
    p.resize(kGrains, kWalls);
    double tag = 0.0;
    auto fill = [&](auto& a) {
        tag += 1.0;
        for (std::size_t k = 0; k < a.size(); ++k) {
            a[k] = static_cast<std::remove_reference_t<decltype(a[0])>>(tag * 1e7 + k);
        }
    };
    p.for_each_particle_array(fill);
    p.for_each_grain_array(fill);
    for (std::size_t k = 0; k < kGrains; ++k) {
        p.id[k] = static_cast<std::uint32_t>(k);
        p.image[k] = -static_cast<std::int64_t>(k);
    }
    return p;
}

std::vector<std::uint32_t> identity() {
    std::vector<std::uint32_t> order(kGrains);
    std::iota(order.begin(), order.end(), 0u);
    return order;
}

std::vector<std::uint32_t> shuffled() {
    std::vector<std::uint32_t> order = identity();
    Random rng(5);
    for (std::size_t k = order.size() - 1; k > 0; --k) {
        std::swap(order[k], order[rng.next_u64() % (k + 1)]);
    }
    return order;
}

/// What a stable slab sort does when a few grains cross a slab edge: each rotates a run
/// of positions by one (the grain moves to the end of the run, the others down one).
std::vector<std::uint32_t> slab_crossings() {
    std::vector<std::uint32_t> order = identity();
    for (std::size_t start : {std::size_t{3}, std::size_t{1000}, kGrains / 2, kGrains - 9}) {
        const std::size_t end = std::min(start + 300, kGrains);
        std::rotate(order.begin() + static_cast<std::ptrdiff_t>(start),
                    order.begin() + static_cast<std::ptrdiff_t>(start + 1),
                    order.begin() + static_cast<std::ptrdiff_t>(end));
    }
    return order;
}

/// Every double array of the store, per particle then per grain, in the store's order.
std::vector<const std::vector<double>*> real_arrays(Particles& p) {
    std::vector<const std::vector<double>*> arrays;
    auto keep = [&](auto& a) {
        if constexpr (std::is_same_v<std::decay_t<decltype(a)>, std::vector<double>>)
            arrays.push_back(&a);
    };
    p.for_each_particle_array(keep);
    p.for_each_grain_array(keep);
    return arrays;
}

void expect_reordered(const std::vector<std::uint32_t>& order, int threads) {
    omp_set_num_threads(threads);
    Particles before = labelled();
    Particles after = labelled();
    ReorderScratch scratch;
    reorder_grains(after, order, scratch);
    const std::vector<const std::vector<double>*> was = real_arrays(before);
    const std::vector<const std::vector<double>*> now = real_arrays(after);
    ASSERT_EQ(was.size(), now.size());
    for (std::size_t a = 0; a < was.size(); ++a) {
        for (std::size_t k = 0; k < kGrains; ++k) {
            ASSERT_EQ((*now[a])[k], (*was[a])[order[k]]) << "array " << a << " grain " << k;
        }
        for (std::size_t k = kGrains; k < was[a]->size(); ++k) {
            ASSERT_EQ((*now[a])[k], (*was[a])[k]) << "array " << a << " wall " << k;
        }
    }
    for (std::size_t k = 0; k < kGrains; ++k) {
        ASSERT_EQ(after.id[k], order[k]);
        ASSERT_EQ(after.image[k], -static_cast<std::int64_t>(order[k]));
    }
    omp_set_num_threads(1);
}

TEST(GrainOrder, FullShuffleMovesEveryArray) {
    expect_reordered(shuffled(), 1);
    expect_reordered(shuffled(), 2);
}

TEST(GrainOrder, SlabCrossingsMoveOnlyTheirRuns) {
    const std::vector<std::uint32_t> order = slab_crossings();
    ASSERT_NE(order, identity());
    expect_reordered(order, 1);
    expect_reordered(order, 2);
}

TEST(GrainOrder, IdentityChangesNothing) {
    expect_reordered(identity(), 2);
}

TEST(GrainOrder, ScratchIsReusedAcrossOrders) {
    // One scratch for a shuffle, then a near-identity: no entry of the first survives.
    Particles p = labelled(), q = labelled();
    ReorderScratch scratch;
    reorder_grains(p, shuffled(), scratch);
    reorder_grains(q, shuffled(), scratch);
    reorder_grains(p, slab_crossings(), scratch);
    Particles r = labelled();
    ReorderScratch fresh;
    reorder_grains(r, shuffled(), fresh);
    reorder_grains(r, slab_crossings(), fresh);
    EXPECT_EQ(p.x, r.x);
    EXPECT_EQ(p.angle3, r.angle3);
    EXPECT_EQ(p.id, r.id);
}

TEST(GrainOrder, ReorderArrayFollowsTheSameOrder) {
    const std::vector<std::uint32_t> order = slab_crossings();
    std::vector<double> a(kGrains), scratch;
    std::iota(a.begin(), a.end(), 0.0);
    reorder_array(a, order, scratch);
    for (std::size_t k = 0; k < kGrains; ++k) ASSERT_EQ(a[k], static_cast<double>(order[k]));
}

}  // namespace
}  // namespace granpipe
