#include "neighbor/displacement_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "state/vector_clones.hpp"

namespace granpipe {

GRANPIPE_VECTOR_CLONES
DisplacementBounds displacement_bounds(const double* __restrict x, const double* __restrict y,
                                       const double* __restrict xr, const double* __restrict yr,
                                       std::size_t n) {
    DisplacementBounds b;
    if (n == 0) return b;
    // Start from the first finite entry's values would need a search; +-inf start values
    // give the same minima and maxima (and NaN never wins a comparison).
    double min_dx = __builtin_inf(), max_dx = -__builtin_inf();
    double min_dy = __builtin_inf(), max_dy = -__builtin_inf(), max_d2 = 0.0;
    // A reduction of minima and maxima: exact in any order, so the vectorised loop gives
    // the bits of the scalar one for finite values.
#pragma omp simd reduction(min : min_dx, min_dy) reduction(max : max_dx, max_dy, max_d2)
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = x[i] - xr[i], dy = y[i] - yr[i];
        const double d2 = dx * dx + dy * dy;
        min_dx = dx < min_dx ? dx : min_dx;
        max_dx = dx > max_dx ? dx : max_dx;
        min_dy = dy < min_dy ? dy : min_dy;
        max_dy = dy > max_dy ? dy : max_dy;
        max_d2 = d2 > max_d2 ? d2 : max_d2;
    }
    if (!(min_dx <= max_dx) || !(min_dy <= max_dy)) return b;  // every entry NaN
    b.min_dx = min_dx;
    b.max_dx = max_dx;
    b.min_dy = min_dy;
    b.max_dy = max_dy;
    b.max_d2 = max_d2;
    b.any = true;
    return b;
}

double DisplacementBounds::extent() const {
    if (!any) return 0.0;
    const double wx = max_dx - min_dx, wy = max_dy - min_dy;
    return std::sqrt(std::max(max_d2, wx * wx + wy * wy));
}

}  // namespace granpipe
