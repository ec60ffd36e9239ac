#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace granpipe {

void CellGrid::build(std::span<const double> x, std::span<const double> y, std::size_t count,
                     double x_lo, double x_hi, double y_lo, double y_hi, double min_cell) {
    build(x, y, Range{0, count}, Range{count, count}, x_lo, x_hi, y_lo, y_hi, min_cell);
}

void CellGrid::build(std::span<const double> x, std::span<const double> y, Range first,
                     Range second, double x_lo, double x_hi, double y_lo, double y_hi,
                     double min_cell) {
    nx_ = std::max(1, static_cast<int>(std::floor((x_hi - x_lo) / min_cell)));
    ny_ = std::max(1, static_cast<int>(std::floor((y_hi - y_lo) / min_cell)));
    x_lo_ = x_lo;
    y_lo_ = y_lo;
    inv_wx_ = nx_ / (x_hi - x_lo);
    inv_wy_ = ny_ / std::max(y_hi - y_lo, min_cell);
    const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
    const std::size_t count = (first.end - first.begin) + (second.end - second.begin);

    start_.assign(n_cells + 1, 0);
    cell_of_.resize(count);
    std::size_t slot = 0;
    for (const Range& r : {first, second}) {
        for (std::size_t k = r.begin; k < r.end; ++k, ++slot) {
            const auto c = static_cast<std::uint32_t>(cell_x(x[k]) * ny_ + cell_y(y[k]));
            cell_of_[slot] = c;
            ++start_[c + 1];
        }
    }
    for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
    members_.resize(count);
    // Stable placement: within a cell, indices stay in increasing order.
    fill_.assign(start_.begin(), start_.end() - 1);
    slot = 0;
    for (const Range& r : {first, second}) {
        for (std::size_t k = r.begin; k < r.end; ++k, ++slot) {
            members_[fill_[cell_of_[slot]]++] = static_cast<std::uint32_t>(k);
        }
    }
}

}  // namespace granpipe
