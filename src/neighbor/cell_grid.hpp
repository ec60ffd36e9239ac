// Uniform cell grid over a rectangle, filled by a counting sort (parallel, with the same
// result on any thread count: neighbor/counting_sort.hpp): the O(N) spatial index
// behind the Verlet lists. Not periodic: periodicity comes from ghost particles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "neighbor/counting_sort.hpp"

namespace granpipe {

class CellGrid {
  public:
    /// Most cells a grid of few points may have; beyond it a grid has at most four cells
    /// per point (memory in proportion to the points, however long the pipe).
    static constexpr std::size_t kMinCellBudget = std::size_t{1} << 16;

    /// Bins points (x[k], y[k]) for k < count into cells at least min_cell wide, covering
    /// [x_lo, x_hi) x [y_lo, y_hi). Points outside are clamped to the border cells. The
    /// cells are at most max(kMinCellBudget, 4 count).
    void build(std::span<const double> x, std::span<const double> y, std::size_t count, double x_lo,
               double x_hi, double y_lo, double y_hi, double min_cell);
    /// The same for the points with index in [first.begin, first.end) or
    /// [second.begin, second.end) (first before second, not overlapping): a grid of one
    /// kind of particle only (mobile grains and their ghosts, or the static walls).
    struct Range {
        std::size_t begin, end;
    };
    void build(std::span<const double> x, std::span<const double> y, Range first, Range second,
               double x_lo, double x_hi, double y_lo, double y_hi, double min_cell);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    /// The column (row) of x (y), clamped to the grid; NaN goes to the first.
    int cell_x(double x) const { return cell_index((x - x_lo_) * inv_wx_, nx_); }
    int cell_y(double y) const { return cell_index((y - y_lo_) * inv_wy_, ny_); }
    /// The indices of the binned points in cell order: cells stored column by column (cx,
    /// then cy), the points of one cell in increasing index order.
    const std::uint32_t* members() const { return members_.data(); }
    /// The slots of the 3 x 3 cells around (cx, cy) that lie in the grid, as at most
    /// three runs of consecutive slots (one per column; a single run when the three rows
    /// span the grid's height, as in a narrow pipe). Returns the number of runs.
    struct Slots {
        std::uint32_t begin, end;
    };
    int neighbourhood(int cx, int cy, Slots (&runs)[3]) const {
        const int ix_lo = cx > 0 ? cx - 1 : 0, ix_hi = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
        const int iy_lo = cy > 0 ? cy - 1 : 0, iy_hi = cy + 1 < ny_ ? cy + 1 : ny_ - 1;
        auto slot = [&](int ix, int iy) {
            return sort_.start()[static_cast<std::size_t>(ix) * static_cast<std::size_t>(ny_) +
                                 static_cast<std::size_t>(iy)];
        };
        if (iy_lo == 0 && iy_hi == ny_ - 1) {  // whole columns: one run
            runs[0] = {slot(ix_lo, 0), slot(ix_hi + 1, 0)};
            return 1;
        }
        int n = 0;
        for (int ix = ix_lo; ix <= ix_hi; ++ix) runs[n++] = {slot(ix, iy_lo), slot(ix, iy_hi + 1)};
        return n;
    }

  private:
    /// floor(u) clamped to [0, n - 1], without a call to floor (the SSE2 baseline has no
    /// rounding instruction): truncation agrees with floor for u >= 0, and u < 0 clamps to
    /// 0 either way.
    static int cell_index(double u, int n) {
        if (!(u >= 1.0)) return 0;
        if (u >= static_cast<double>(n - 1)) return n - 1;
        return static_cast<int>(u);
    }

    int nx_ = 1, ny_ = 1;
    double x_lo_ = 0, y_lo_ = 0, inv_wx_ = 1, inv_wy_ = 1;
    std::vector<std::uint32_t> members_;  // point indices grouped by cell
    CountingSort sort_;  // the binning, on all threads; start(): nx*ny + 1 offsets into members_
};

}  // namespace granpipe
