// OLS straight-line fit; see linear_fit.hpp.
#include "analysis/linear_fit.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

LinearFit fit_line(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size() || x.size() < 3)
        throw InputError("fit_line: need at least 3 (x, y) pairs of equal length");
    LinearFit f;
    f.n = x.size();
    double c00 = 0.0, c01 = 0.0, c11 = 0.0, sumsq = 0.0;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &c00, &c01, &c11,
                   &sumsq);
    f.intercept_error = std::sqrt(c00);
    f.slope_error = std::sqrt(c11);
    const double vy = variance(y) * static_cast<double>(y.size() - 1);
    f.r_squared = vy > 0.0 ? 1.0 - sumsq / vy : 1.0;
    return f;
}

GRANPIPE_JSON_FIELDS(LinearFit, intercept, slope, intercept_error, slope_error, r_squared, n)

}  // namespace granpipe::analysis
