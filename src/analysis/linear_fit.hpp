// Ordinary least-squares straight-line fit y = intercept + slope x (GSL gsl_fit_linear),
// with standard errors estimated from the scatter of the residuals.
#pragma once

#include <nlohmann/json.hpp>
#include <span>

namespace granpipe::analysis {

struct LinearFit {
    double intercept = 0.0;
    double slope = 0.0;
    double intercept_error = 0.0;  ///< standard error, from the residual scatter
    double slope_error = 0.0;      ///< standard error, from the residual scatter
    double r_squared = 0.0;
    std::size_t n = 0;
};

/// OLS fit; needs n >= 3 points (throws granpipe::InputError otherwise).
LinearFit fit_line(std::span<const double> x, std::span<const double> y);

void to_json(nlohmann::json& j, const LinearFit& f);
void from_json(const nlohmann::json& j, LinearFit& f);

}  // namespace granpipe::analysis
