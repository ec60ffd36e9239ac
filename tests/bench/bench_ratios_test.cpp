// The ratio columns of `granpipe bench` (bench/bench_suite.hpp): ratios taken round by
// round between windows timed side by side, their median and range; the host yardstick
// timed next to them; and the suite run end to end on a small pipe.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_suite.hpp"
#include "bench/host_yardstick.hpp"

namespace granpipe {
namespace {

TEST(BenchRatios, PairedRatioIsTheMedianOfTheRatiosWithinARound) {
    // The host slows down by half in round 2: each side of the ratio sees it, the ratio
    // does not. The ratio of the medians (1950 / 1000 = 1.95) would be wrong.
    const std::vector<double> two_threads = {1800, 900, 3000, 2100};
    const std::vector<double> one_thread = {1000, 500, 1600, 1000};
    const PairedRatio r = paired_ratio(two_threads, one_thread);
    EXPECT_DOUBLE_EQ(r.low, 1.8);
    EXPECT_DOUBLE_EQ(r.high, 2.1);
    EXPECT_DOUBLE_EQ(r.median, 0.5 * (1.8 + 1.875)) << "even count: mean of the middle two";
    const PairedRatio odd = paired_ratio({3, 10, 8}, {1, 4, 2});
    EXPECT_DOUBLE_EQ(odd.median, 3.0);
    EXPECT_DOUBLE_EQ(odd.low, 2.5);
    EXPECT_DOUBLE_EQ(odd.high, 4.0);
}

TEST(BenchRatios, UnmatchedRoundsAreLeftOutAndNoneIsNotMeasured) {
    const PairedRatio r = paired_ratio({2, 4, 100}, {1, 2});
    EXPECT_DOUBLE_EQ(r.median, 2.0);
    EXPECT_DOUBLE_EQ(r.high, 2.0);
    EXPECT_TRUE(std::isnan(paired_ratio({}, {1.0}).median));
}

TEST(HostYardstick, RatesAreFiniteAndPositiveOnAnyTeam) {
    Particles p;
    p.resize(5000, 10);
    for (int threads : {1, 2, 3}) {
        const double ops = host_arithmetic_rate(threads);
        const double bytes = host_streaming_rate(p, threads);
        EXPECT_TRUE(std::isfinite(ops) && ops > 0.0) << threads;
        EXPECT_TRUE(std::isfinite(bytes) && bytes > 0.0) << threads;
    }
    EXPECT_EQ(host_streaming_rate(Particles{}, 2), 0.0) << "nothing to stream";
}

TEST(BenchRatios, EachThreadCountOnceInTheOrderGiven) {
    EXPECT_EQ(distinct_thread_counts({2, 1, 2, 1, 3}), (std::vector<int>{2, 1, 3}));
    EXPECT_EQ(distinct_thread_counts({1}), (std::vector<int>{1}));
}

TEST(BenchSuite, RowsCarryRoundsAndRatiosAgainstTheirPairedWindows) {
    BenchOptions o;
    o.sizes = {1200, 6000};
    o.threads = {1, 2, 1};
    o.rounds = 2;
    o.steps = 20;
    o.warmup_steps = 50;
    o.paper_row = false;
    o.history_law = false;
    std::ostringstream out;
    const std::vector<BenchRow> rows = run_bench_suite(o, out);
    ASSERT_EQ(rows.size(), 4u) << out.str();
    EXPECT_EQ(rows[0].grains, 1200);
    EXPECT_EQ(rows[0].threads, 1);
    EXPECT_EQ(rows[1].threads, 2);
    EXPECT_EQ(rows[2].grains, 6000);
    for (const BenchRow& r : rows) {
        EXPECT_EQ(r.rounds, 2);
        EXPECT_GT(r.steps_per_s, 0.0);
        EXPECT_NEAR(r.ns_per_grain_step * r.steps_per_s * static_cast<double>(r.grains), 1e9, 1e-3);
        // The time split: parts of the windows' time, each counted once (nested in the
        // window, so at most all of it; how much is the host's business, not a test's).
        // These systems are too short for blocks: every step runs on its own.
        EXPECT_EQ(r.blocked_share, 0.0);
        EXPECT_GE(r.rebuild_time_share, 0.0);
        EXPECT_GT(r.plain_time_share, 0.0);
        EXPECT_LE(r.rebuild_time_share + r.plain_time_share, 1.0);
    }
    // 1,200 grains on one thread against the 6,000-grain reference: a real measurement.
    EXPECT_GT(rows[0].cost_vs_6000.median, 0.0);
    EXPECT_LE(rows[0].cost_vs_6000.low, rows[0].cost_vs_6000.median);
    EXPECT_GE(rows[0].cost_vs_6000.high, rows[0].cost_vs_6000.median);
    EXPECT_TRUE(std::isnan(rows[0].speedup.median)) << "one thread";
    EXPECT_GT(rows[1].speedup.median, 0.0);
    // The host yardstick of the same rounds, for the rows that have a speedup.
    EXPECT_TRUE(std::isnan(rows[0].host_arithmetic.median)) << "one thread";
    EXPECT_GT(rows[1].host_arithmetic.median, 0.0);
    EXPECT_GT(rows[1].host_streaming.median, 0.0);
    EXPECT_LE(rows[1].host_streaming.low, rows[1].host_streaming.high);
    EXPECT_TRUE(std::isnan(rows[1].cost_vs_6000.median)) << "two threads";
    EXPECT_EQ(rows[2].cost_vs_6000.median, 1.0) << "the reference itself";
    EXPECT_NE(out.str().find("2 interleaved rounds"), std::string::npos) << out.str();
}

TEST(BenchSuite, HistoryLawRowsFollowEachSystemWithTheirCostAgainstThePapersLaw) {
    BenchOptions o;
    o.sizes = {1200};
    o.threads = {1, 2};
    o.rounds = 2;
    o.steps = 20;
    o.warmup_steps = 50;
    o.paper_row = true;
    std::ostringstream out;
    const std::vector<BenchRow> rows = run_bench_suite(o, out);
    ASSERT_EQ(rows.size(), 8u) << out.str();
    const char* names[] = {"paper", "paper", "paper-h", "paper-h",
                           "tiled", "tiled", "tiled-h", "tiled-h"};
    for (std::size_t k = 0; k < rows.size(); ++k) {
        EXPECT_STREQ(rows[k].system, names[k]);
        const bool h = std::string(names[k]).ends_with("-h");
        EXPECT_EQ(std::isnan(rows[k].cost_vs_paper_law.median), !h) << k;
        if (h) {
            EXPECT_GT(rows[k].cost_vs_paper_law.median, 0.0) << k;
        }
        EXPECT_EQ(rows[k].rounds, 2);
    }
    EXPECT_EQ(rows[6].grains, rows[4].grains);
    EXPECT_EQ(history_law(ContactLaw{}).tangential_model, TangentialModel::SpringCoulomb);
}

}  // namespace
}  // namespace granpipe
