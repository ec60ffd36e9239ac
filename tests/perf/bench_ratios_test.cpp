// The ratio columns of `granpipe bench` (engine/bench_suite.hpp): the cost per grain-step
// against the one-thread 6,000-grain row, and the speedup against the last one-thread
// row of the same system.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/bench_suite.hpp"

namespace granpipe {
namespace {

BenchRow row(const char* system, std::int64_t grains, int threads, double steps_per_s) {
    BenchRow r;
    r.system = system;
    r.grains = grains;
    r.threads = threads;
    r.steps_per_s = steps_per_s;
    r.ns_per_grain_step = 1e9 / (steps_per_s * static_cast<double>(grains));
    return r;
}

TEST(BenchRatios, CostAgainstSixThousandAndSpeedupAgainstOneThread) {
    const std::vector<BenchRow> measured = {
        row("paper", 600, 1, 200000), row("paper", 600, 2, 190000),
        row("tiled", 6000, 1, 20000),                                // 8.33 ns
        row("tiled", 6000, 2, 25000), row("tiled", 60000, 1, 1000),  // 16.7 ns
        row("tiled", 60000, 2, 1900), row("tiled", 60000, 1, 1250),
        row("tiled", 60000, 2, 2000),
    };
    std::vector<BenchRow> rows;
    for (BenchRow r : measured) {
        fill_ratios(rows, r);
        rows.push_back(r);
    }
    EXPECT_TRUE(std::isnan(rows[0].cost_vs_6000)) << "no 6,000-grain row yet";
    EXPECT_TRUE(std::isnan(rows[0].speedup)) << "one thread";
    EXPECT_NEAR(rows[1].speedup, 0.95, 1e-12);
    EXPECT_TRUE(std::isnan(rows[1].cost_vs_6000)) << "two threads";
    EXPECT_EQ(rows[2].cost_vs_6000, 1.0);
    EXPECT_NEAR(rows[3].speedup, 1.25, 1e-12);
    EXPECT_NEAR(rows[4].cost_vs_6000, 2.0, 1e-12);
    EXPECT_NEAR(rows[5].speedup, 1.9, 1e-12);
    EXPECT_NEAR(rows[6].cost_vs_6000, 1.6, 1e-12);
    EXPECT_NEAR(rows[7].speedup, 1.6, 1e-12) << "against the last one-thread row";
}

}  // namespace
}  // namespace granpipe
