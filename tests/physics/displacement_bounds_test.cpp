// The staleness criterion of the Verlet lists (neighbor/displacement_bounds.hpp): a common
// shift of every grain is free up to a skin relative to the walls, two grains closing in
// on each other may together move less than a skin; the bounds are exact in any split.
#include "neighbor/displacement_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/random.hpp"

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

}  // namespace
}  // namespace granpipe
