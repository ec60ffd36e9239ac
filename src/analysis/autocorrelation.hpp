// Error bars for means of correlated time series: the integrated autocorrelation time
// with Sokal's automatic window (A. D. Sokal, "Monte Carlo methods in statistical
// mechanics", Cargese lectures 1996, sec. 3; window c = 5) and Flyvbjerg-Petersen
// blocking (J. Chem. Phys. 91, 461 (1989)).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

/// Normalised autocorrelation rho(t), t = 0..n-1, via FFTW (zero-padded, mean removed).
std::vector<double> autocorrelation(std::span<const double> x);

/// tau_int = 1/2 + sum_{t=1}^{W} rho(t), in samples, with the smallest window W >= c tau_int(W).
/// So the variance of the mean is 2 tau_int var / n (tau_int = 1/2 for white noise).
double integrated_autocorrelation_time(std::span<const double> x, double window_c = 5.0);

/// Flyvbjerg-Petersen blocking: the standard error of the mean at the first blocking level
/// where it stops growing (within its own error), or the largest level with >= 16 blocks.
double blocking_standard_error(std::span<const double> x);

struct SeriesStatistics {
    std::size_t n = 0;
    double mean = 0.0;
    double stddev = 0.0;
    double relative_fluctuation = 0.0;  ///< stddev / |mean|
    double tau_int_samples = 0.0;       ///< integrated autocorrelation time, in samples
    double standard_error = 0.0;        ///< stddev sqrt(2 tau_int / n)
    double blocking_standard_error = 0.0;
};

/// All of the above for one series (n >= 2).
SeriesStatistics series_statistics(std::span<const double> x);

void to_json(nlohmann::json& j, const SeriesStatistics& s);
void from_json(const nlohmann::json& j, SeriesStatistics& s);

}  // namespace granpipe::analysis
