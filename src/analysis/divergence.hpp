// Divergence of twin runs (Poschel 1994: slightly different initial conditions give the
// same energy history but very different density waves). Exponential growth
// d(t) ~ d0 exp(lambda t) of a separation, fitted by log-linear least squares, and the
// sample-by-sample correlation of two density fields.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "analysis/linear_fit.hpp"
#include "observe/density_series.hpp"

namespace granpipe::analysis {

struct DivergenceParams {
    /// Fit range in s; if t_hi_s > t_lo_s it is used as given, else chosen automatically:
    /// floor = median of d over the first floor_fraction of the samples (at least 3);
    /// saturation = median of d over the last saturation_fraction (at least 3); the fit uses
    /// the samples from the first one with d > floor_factor * floor up to (excluding) the
    /// first later one with d > saturation_ratio * saturation.
    double t_lo_s = 0.0;
    double t_hi_s = 0.0;
    double floor_fraction = 0.02;
    double floor_factor = 10.0;
    double saturation_fraction = 0.2;
    double saturation_ratio = 0.1;
};

struct Divergence {
    double rate_per_s = 0.0;        ///< lambda, 1/s
    double rate_error_per_s = 0.0;  ///< OLS standard error
    double t_lo_s = 0.0;
    double t_hi_s = 0.0;
    double floor = 0.0;
    double saturation = 0.0;
    double e_folds = 0.0;      ///< ln(d_hi / d_lo) over the fit range
    bool range_ok = false;     ///< >= 5 points and >= 1 e-fold
    std::string range_method;  ///< "given" or "automatic"
    LinearFit fit;             ///< ln d vs t
};

/// time_s and d (positive; non-positive values are skipped) of equal length.
Divergence fit_divergence(std::span<const double> time_s, std::span<const double> d,
                          const DivergenceParams& params = {});

/// Pearson correlation of two density fields, per sample (fields with the same sample and
/// bin counts). NaN where either profile is constant.
std::vector<double> field_correlation(const DensitySeries& a, const DensitySeries& b);

/// Root-mean-square difference of two density fields per sample (a separation d(t) for
/// fit_divergence).
std::vector<double> field_distance(const DensitySeries& a, const DensitySeries& b);

void to_json(nlohmann::json& j, const Divergence& d);
void from_json(const nlohmann::json& j, Divergence& d);

}  // namespace granpipe::analysis
