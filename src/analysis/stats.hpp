// Elementary descriptive statistics shared by the analysis layer (fixed-order sums, so
// results are bit-for-bit reproducible).
#pragma once

#include <span>
#include <vector>

namespace granpipe::analysis {

/// Arithmetic mean; NaN for an empty sample.
double mean(std::span<const double> x);

/// Unbiased sample variance (divisor n-1); NaN for n < 2.
double variance(std::span<const double> x);

/// Sample standard deviation sqrt(variance); NaN for n < 2.
double stddev(std::span<const double> x);

/// Median (average of the two central values for even n); NaN for an empty sample.
double median(std::span<const double> x);

/// Pearson correlation coefficient of two equally long samples; NaN if either is constant.
double pearson_correlation(std::span<const double> a, std::span<const double> b);

/// Unwraps a periodic coordinate (period `period`, e.g. the pipe length L in m): each
/// successive difference is replaced by its minimal image in (-period/2, period/2].
/// Idempotent on an already unwrapped series whose steps are below period/2.
std::vector<double> unwrap_periodic(std::span<const double> x, double period);

/// Minimal image of a displacement dx in a periodic domain of length `period`.
double minimal_image(double dx, double period);

/// Wraps x into [0, period).
double wrap_periodic(double x, double period);

}  // namespace granpipe::analysis
