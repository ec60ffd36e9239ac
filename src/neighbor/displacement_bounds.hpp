// When do Verlet lists go stale? Every pair left out of the lists was at least
// r_a + r_b + skin apart at the rebuild, so none can touch while each pair's relative
// displacement stays below the skin:
//   grain and wall grain (walls never move): |d_i| < skin;
//   two grains: |d_i - d_j| <= |d_i - c| + |d_j - c| < skin for any common shift c;
//     with c the centre of the box bounding all displacements, |d_k - c| is at most half
//     the box's diagonal, so a box diagonal below the skin suffices.
// The common shift is what pays: in a flowing pipe every grain moves with the flow, and
// the lists last until the grains have moved a skin relative to the walls and the spread
// of their displacements reaches a skin, instead of until one grain has moved half a skin
// (the classic criterion). Ghost images move with their originals.
//
// The bounds are minima and maxima, exact in any order of evaluation, so the decision is
// the same for any split of the grains among threads or slabs. A NaN displacement never
// updates them (as the comparisons it replaces did not).
#pragma once

#include <cstddef>

namespace granpipe {

struct DisplacementBounds {
    double min_dx = 0.0, max_dx = 0.0, min_dy = 0.0, max_dy = 0.0;
    double max_d2 = 0.0;  ///< largest |d|^2
    bool any = false;     ///< false: no grain seen yet

    void merge(const DisplacementBounds& o) {
        if (!o.any) return;
        if (!any) {
            *this = o;
            return;
        }
        min_dx = o.min_dx < min_dx ? o.min_dx : min_dx;
        max_dx = o.max_dx > max_dx ? o.max_dx : max_dx;
        min_dy = o.min_dy < min_dy ? o.min_dy : min_dy;
        max_dy = o.max_dy > max_dy ? o.max_dy : max_dy;
        max_d2 = o.max_d2 > max_d2 ? o.max_d2 : max_d2;
    }
    /// The larger of the largest displacement and the diagonal of the box bounding them
    /// (m): the lists are stale once it reaches the skin (stale(), without the square
    /// root, decides; this is for forecasts).
    double extent() const;
    /// True when the lists built with this skin may miss a contact (see above).
    bool stale(double skin) const {
        if (!any) return false;
        const double wx = max_dx - min_dx, wy = max_dy - min_dy, s2 = skin * skin;
        return max_d2 >= s2 || wx * wx + wy * wy >= s2;
    }
};

/// The bounds of the displacements (x[i] - xr[i], y[i] - yr[i]) of i in [0, n).
DisplacementBounds displacement_bounds(const double* x, const double* y, const double* xr,
                                       const double* yr, std::size_t n);

}  // namespace granpipe
