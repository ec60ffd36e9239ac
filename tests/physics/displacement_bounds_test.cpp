// The staleness criterion of the Verlet lists (neighbor/displacement_bounds.hpp): a common
// shift of every grain is free up to a skin relative to the walls, two grains closing in
// on each other may together move less than a skin; the bounds are exact in any split.
// Also the forecast of how long the lists hold (neighbor/stale_forecast.hpp).
#include "neighbor/displacement_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/random.hpp"
#include "neighbor/stale_forecast.hpp"

namespace granpipe {
namespace {

constexpr double kSkin = 0.002;

DisplacementBounds bounds_of(const std::vector<double>& dx, const std::vector<double>& dy) {
    const std::vector<double> zero(dx.size(), 0.0);
    return displacement_bounds(dx.data(), dy.data(), zero.data(), zero.data(), dx.size());
}

TEST(DisplacementBounds, CommonShiftIsLimitedByTheWallsOnly) {
    // Every grain moved by the same 0.9 skin along the axis: no pair of grains came
    // closer, and no grain moved a skin towards a wall grain.
    EXPECT_FALSE(bounds_of({0.9 * kSkin, 0.9 * kSkin, 0.9 * kSkin}, {0.0, 0.0, 0.0}).stale(kSkin));
    // The classic criterion (one grain beyond half a skin) would have rebuilt long ago;
    // a whole skin relative to the walls is too far.
    EXPECT_TRUE(bounds_of({kSkin, kSkin, kSkin}, {0.0, 0.0, 0.0}).stale(kSkin));
    EXPECT_TRUE(bounds_of({0.0, 0.6 * kSkin}, {0.0, 0.8 * kSkin}).stale(kSkin));  // |d| = skin
}

TEST(DisplacementBounds, TwoGrainsClosingInShareTheSkin) {
    EXPECT_FALSE(bounds_of({0.49 * kSkin, -0.49 * kSkin}, {0.0, 0.0}).stale(kSkin));
    EXPECT_TRUE(bounds_of({0.5 * kSkin, -0.5 * kSkin}, {0.0, 0.0}).stale(kSkin));
    // Across as well as along: the box of displacements 0.6 x 0.8 skin has diagonal 1.
    EXPECT_TRUE(bounds_of({0.0, 0.6 * kSkin}, {0.8 * kSkin, 0.0}).stale(kSkin));
    EXPECT_FALSE(bounds_of({0.0, 0.59 * kSkin}, {0.79 * kSkin, 0.0}).stale(kSkin));
}

TEST(DisplacementBounds, MergedPartsEqualTheWhole) {
    Random rng(5);
    const std::size_t n = 1000;
    std::vector<double> x(n), y(n), xr(n), yr(n);
    for (std::size_t i = 0; i < n; ++i) {
        xr[i] = rng.uniform(0.0, 1.0);
        yr[i] = rng.uniform(0.0, 0.05);
        x[i] = xr[i] + rng.uniform(-1e-3, 2e-3);
        y[i] = yr[i] + rng.uniform(-1e-3, 1e-3);
    }
    const DisplacementBounds whole =
        displacement_bounds(x.data(), y.data(), xr.data(), yr.data(), n);
    for (std::size_t cut : {std::size_t{1}, std::size_t{333}, std::size_t{999}}) {
        DisplacementBounds parts =
            displacement_bounds(x.data(), y.data(), xr.data(), yr.data(), cut);
        parts.merge(displacement_bounds(x.data() + cut, y.data() + cut, xr.data() + cut,
                                        yr.data() + cut, n - cut));
        EXPECT_EQ(parts.min_dx, whole.min_dx);
        EXPECT_EQ(parts.max_dx, whole.max_dx);
        EXPECT_EQ(parts.min_dy, whole.min_dy);
        EXPECT_EQ(parts.max_dy, whole.max_dy);
        EXPECT_EQ(parts.max_d2, whole.max_d2);
    }
    // And the extremes are the true ones.
    double lo = 1.0, hi = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = std::min(lo, x[i] - xr[i]);
        hi = std::max(hi, x[i] - xr[i]);
    }
    EXPECT_EQ(whole.min_dx, lo);
    EXPECT_EQ(whole.max_dx, hi);
}

TEST(DisplacementBounds, NothingSeenIsNeverStale) {
    EXPECT_FALSE(bounds_of({}, {}).stale(kSkin));
    DisplacementBounds none;
    none.merge(bounds_of({0.5 * kSkin, -0.5 * kSkin}, {0.0, 0.0}));
    EXPECT_TRUE(none.stale(kSkin));
}

TEST(DisplacementBounds, ExtentReachesTheSkinExactlyWhenStale) {
    // The larger of the largest displacement and the box diagonal.
    EXPECT_DOUBLE_EQ(bounds_of({0.0, 0.6 * kSkin}, {0.8 * kSkin, 0.0}).extent(), kSkin);
    EXPECT_DOUBLE_EQ(bounds_of({0.3 * kSkin, 0.3 * kSkin}, {0.4 * kSkin, 0.4 * kSkin}).extent(),
                     0.5 * kSkin);  // a common shift: |d| = 0.5 skin, box of zero size
    EXPECT_EQ(DisplacementBounds{}.extent(), 0.0);
    for (double f : {0.5, 0.99, 1.0, 1.5}) {
        const DisplacementBounds b = bounds_of({f * kSkin, 0.0}, {0.0, 0.0});
        EXPECT_EQ(b.stale(kSkin), b.extent() >= kSkin) << f;
    }
}

/// Bounds of a common shift by d along the axis.
DisplacementBounds shifted(double d) {
    return bounds_of({d, d}, {0.0, 0.0});
}

TEST(StaleForecast, ExtrapolatesTheFastestGrowthWithAMargin) {
    StaleForecast f;
    // 0.012 skin per step for 10 steps since the rebuild: 0.88 skin left, at 1.25 x 0.012
    // skin per step 58.7 more steps: 58, and this one.
    for (int k = 1; k <= 10; ++k) f.observe(shifted(0.012 * kSkin * k), 1);
    EXPECT_EQ(f.steps_holding(kSkin), 59);
    // A faster step sets the rate: 0.05 skin in one step, 0.83 left: 13.3 steps.
    f.observe(shifted(0.17 * kSkin), 1);
    EXPECT_EQ(f.steps_holding(kSkin), 14);
    // Slower steps do not lower it: 0.01 more, 0.82 left, still at 0.05 per step.
    f.observe(shifted(0.18 * kSkin), 1);
    EXPECT_EQ(f.steps_holding(kSkin), 14);
    // Past the skin, nothing holds.
    f.observe(shifted(1.1 * kSkin), 1);  // 0.92 skin in one step
    EXPECT_EQ(f.steps_holding(kSkin), 0);
    // After a rebuild the last interval's rate still counts (nothing moved yet): 1 skin
    // at 1.25 x 0.92 per step is 0.87 steps, so only this one.
    EXPECT_EQ(f.steps_holding_after_rebuild(kSkin), 1);
    f.observe(shifted(0.001 * kSkin), 2);  // the first step of the new interval
    EXPECT_EQ(f.steps_holding(kSkin), 1);
    // An interval later, with slow steps again, the fast one is forgotten.
    for (int k = 1; k <= 5; ++k) f.observe(shifted(0.012 * kSkin * k), 3);
    EXPECT_EQ(f.steps_holding(kSkin), 1 + 62);  // 0.94 / (1.25 x 0.012) = 62.7
}

TEST(StaleForecast, NoMotionHoldsForever) {
    StaleForecast f;
    f.observe(shifted(0.0), 0);
    f.observe(shifted(0.0), 0);
    EXPECT_GT(f.steps_holding(kSkin), 1000000);
    EXPECT_GT(f.steps_holding_after_rebuild(kSkin), 1000000);
}

}  // namespace
}  // namespace granpipe
