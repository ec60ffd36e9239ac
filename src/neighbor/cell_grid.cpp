#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace granpipe {

namespace {

/// Cells of at least `min_cell` along `extent`: at least 1, at most `cap`, counted in
/// floating point (an extent of 1e12 cells, or a NaN, must not overflow an int).
int cells_along(double extent, double min_cell, std::size_t cap) {
    const double fit = std::floor(extent / min_cell);
    const double most = static_cast<double>(std::min<std::size_t>(cap, INT32_MAX));
    if (!(fit >= 1.0)) return 1;
    return static_cast<int>(std::min(fit, most));
}

}  // namespace

void CellGrid::build(std::span<const double> x, std::span<const double> y, std::size_t count,
                     double x_lo, double x_hi, double y_lo, double y_hi, double min_cell) {
    build(x, y, Range{0, count}, Range{count, count}, x_lo, x_hi, y_lo, y_hi, min_cell);
}

void CellGrid::build(std::span<const double> x, std::span<const double> y, Range first,
                     Range second, double x_lo, double x_hi, double y_lo, double y_hi,
                     double min_cell) {
    const std::size_t count = (first.end - first.begin) + (second.end - second.begin);
    // Fewer, wider cells are as correct (a cell only has to be at least min_cell wide),
    // so a long, sparse pipe gets cells in proportion to its points, not to its length.
    const std::size_t budget = std::max(kMinCellBudget, 4 * count);
    ny_ = cells_along(y_hi - y_lo, min_cell, budget);
    nx_ = cells_along(x_hi - x_lo, min_cell, budget / static_cast<std::size_t>(ny_));
    x_lo_ = x_lo;
    y_lo_ = y_lo;
    inv_wx_ = nx_ / (x_hi - x_lo);
    inv_wy_ = ny_ / std::max(y_hi - y_lo, min_cell);
    const std::size_t n_cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

    // Stable: within a cell, indices stay in increasing order.
    const std::size_t first_count = first.end - first.begin;
    auto point = [&](std::size_t slot) {
        return slot < first_count ? first.begin + slot : second.begin + (slot - first_count);
    };
    sort_.count(count, n_cells, [&](std::size_t slot) {
        const std::size_t k = point(slot);
        return static_cast<std::uint32_t>(cell_x(x[k]) * ny_ + cell_y(y[k]));
    });
    members_.resize(count);
    sort_.place(members_,
                [&](std::size_t slot) { return static_cast<std::uint32_t>(point(slot)); });
}

}  // namespace granpipe
