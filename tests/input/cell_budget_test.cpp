// Cell counts are computed in floating point and bounded by the points they hold: a long,
// sparse pipe (or a NaN extent) neither overflows an int nor allocates a cell per
// reach of its length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "neighbor/cell_grid.hpp"
#include "neighbor/slab_partition.hpp"

namespace granpipe {
namespace {

std::size_t cells(const CellGrid& g) {
    return static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny());
}

TEST(CellBudget, ASparseLongPipeGetsCellsInProportionToItsPoints) {
    // 3 grains in a pipe 1e8 reaches long: 1e8 cells before (1.2 GB of counts).
    const std::vector<double> x{0.0, 1.0e5, 2.2e6}, y{0.01, 0.02, 0.03};
    CellGrid grid;
    grid.build(x, y, x.size(), 0.0, 2.2e6, 0.0, 0.05, 0.022);
    EXPECT_LE(cells(grid), CellGrid::kMinCellBudget);
    EXPECT_GE(grid.nx(), 1);
    // Each point is still found in its own neighbourhood.
    for (std::size_t k = 0; k < x.size(); ++k) {
        CellGrid::Slots runs[3];
        const int n = grid.neighbourhood(grid.cell_x(x[k]), grid.cell_y(y[k]), runs);
        bool found = false;
        for (int r = 0; r < n; ++r)
            for (std::uint32_t s = runs[r].begin; s < runs[r].end; ++s)
                found = found || grid.members()[s] == k;
        EXPECT_TRUE(found) << "point " << k;
    }
}

TEST(CellBudget, ExtentsBeyondAnIntGiveAValidGrid) {
    const std::vector<double> x{0.0}, y{0.0};
    for (const double extent : {1e12, 1e300, std::numeric_limits<double>::infinity()}) {
        CellGrid grid;
        grid.build(x, y, 1, 0.0, extent, 0.0, 0.05, 0.022);
        EXPECT_GE(grid.nx(), 1) << extent;
        EXPECT_LE(cells(grid), CellGrid::kMinCellBudget) << extent;
    }
    CellGrid nan_grid;
    nan_grid.build(x, y, 1, 0.0, std::nan(""), 0.0, 0.05, 0.022);
    EXPECT_EQ(nan_grid.nx(), 1);
}

TEST(CellBudget, ManyPointsKeepTheirCells) {
    // The budget never coarsens a dense grid: 4 cells per point is far above a pipe's
    // 0.5 cells per grain, so the paper's system keeps its 302 x 2 cells.
    std::vector<double> x(2200), y(2200);
    for (std::size_t k = 0; k < x.size(); ++k) {
        x[k] = 6.66 * static_cast<double>(k) / static_cast<double>(x.size());
        y[k] = 0.05 * static_cast<double>(k % 7) / 7.0;
    }
    CellGrid grid;
    grid.build(x, y, x.size(), -0.022, 6.66 + 0.022, 0.0, 0.05, 0.022);
    EXPECT_EQ(grid.nx(), static_cast<int>(std::floor((6.66 + 0.044) / 0.022)));
    EXPECT_EQ(grid.ny(), 2);
}

TEST(SlabCount, HugePipesAreCountedWithoutOverflow) {
    EXPECT_EQ(slab_count(60000, 1e300, 0.022, 1000), 60u);
    EXPECT_EQ(slab_count(60000, std::nan(""), 0.022, 1000), 1u);
    EXPECT_EQ(slab_count(60000, 6.66 * 100, 0.022, 1000), 60u);
}

}  // namespace
}  // namespace granpipe
