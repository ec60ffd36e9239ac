// The parallel stable counting sort of the cell grid and the slab order
// (neighbor/counting_sort.hpp) against std::stable_sort, on 1, 2 and 3 threads, and its
// "already in order" answer, which must see the seams between the threads' runs.
#include "neighbor/counting_sort.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/random.hpp"

namespace granpipe {
namespace {

struct Sorted {
    std::vector<std::uint32_t> out, start;
    bool in_order;
};

Sorted sort_keys(const std::vector<std::uint32_t>& key, std::size_t keys, int threads) {
    omp_set_num_threads(threads);
    CountingSort sort;
    Sorted s;
    s.in_order = sort.count(key.size(), keys, [&](std::size_t i) { return key[i]; });
    s.out.assign(key.size(), UINT32_MAX);
    sort.place(s.out, [](std::size_t i) { return static_cast<std::uint32_t>(i) + 7; });
    s.start = sort.start();
    return s;
}

class CountingSortTest : public ::testing::Test {
  protected:
    void TearDown() override { omp_set_num_threads(saved_); }
    int saved_ = omp_get_max_threads();
};

TEST_F(CountingSortTest, PlacesLikeAStableSortOnAnyThreadCount) {
    Random rng(11);
    for (std::size_t n : {0u, 1u, 100u, 4095u, 4096u, 20000u}) {
        // Few keys, many, and more keys than items (a cell grid: the key blocks of the
        // offsets pass are then mostly empty cells).
        for (std::size_t keys : {1u, 3u, 1000u, 50000u}) {
            std::vector<std::uint32_t> key(n);
            for (auto& k : key) k = static_cast<std::uint32_t>(rng.uniform(0.0, 1.0) * keys) % keys;
            std::vector<std::uint32_t> expected(n);
            std::iota(expected.begin(), expected.end(), 0u);
            std::stable_sort(expected.begin(), expected.end(),
                             [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
            for (auto& e : expected) e += 7;
            for (int threads : {1, 2, 3}) {
                const Sorted s = sort_keys(key, keys, threads);
                ASSERT_EQ(s.out, expected) << n << " items, " << keys << " keys, " << threads;
                ASSERT_EQ(s.start.size(), keys + 1);
                for (std::size_t k = 0; k < keys; ++k) {
                    const auto count = static_cast<std::uint32_t>(
                        std::count(key.begin(), key.end(), static_cast<std::uint32_t>(k)));
                    ASSERT_EQ(s.start[k + 1] - s.start[k], count) << "key " << k;
                }
                EXPECT_EQ(s.start[keys], n);
            }
        }
    }
}

TEST_F(CountingSortTest, InOrderOnlyWhenTheKeysNeverDecreaseAcrossTheRuns) {
    const std::size_t n = 30000;
    std::vector<std::uint32_t> key(n);
    for (std::size_t i = 0; i < n; ++i) key[i] = static_cast<std::uint32_t>(i / 100);
    for (int threads : {1, 2, 3}) EXPECT_TRUE(sort_keys(key, n / 100, threads).in_order);
    // Each half in order, but the second starts lower: only the seam shows it.
    std::vector<std::uint32_t> halves(n);
    for (std::size_t i = 0; i < n; ++i) halves[i] = static_cast<std::uint32_t>((i % (n / 2)) / 100);
    for (int threads : {1, 2, 3}) EXPECT_FALSE(sort_keys(halves, n / 200, threads).in_order);
    key[n - 1] = 0;  // one item out of order at the very end
    for (int threads : {1, 2, 3}) EXPECT_FALSE(sort_keys(key, n / 100, threads).in_order);
}

}  // namespace
}  // namespace granpipe
