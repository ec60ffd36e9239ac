// Continuous power-law fit p(x) = (alpha - 1)/x_min (x/x_min)^(-alpha), x >= x_min, by
// maximum likelihood with x_min chosen to minimise the Kolmogorov-Smirnov distance.
// Reference: A. Clauset, C. R. Shalizi, M. E. J. Newman, "Power-law distributions in
// empirical data", SIAM Rev. 51, 661 (2009) (CSN), eqs. (3.1)-(3.2) and section 3.3.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct PowerLawFitParams {
    /// Smallest tail size n_tail (points with x >= x_min) accepted while scanning x_min.
    /// CSN warn that alpha is biased and the KS scan unreliable for small tails; 50 is the
    /// default (CSN fig. 3.3: the MLE is good to a few % above n ~ 50).
    std::size_t min_tail = 50;
    /// If > 0, x_min is fixed to this value (no scan).
    double fixed_xmin = 0.0;
    /// At most this many x_min candidates are scanned (0: all). Each candidate costs a KS
    /// pass over its tail, so a scan over every distinct value is O(n^2), and the
    /// bootstrap repeats it n_bootstrap times: 13,000 plug distances (a 60,000-grain run)
    /// took minutes. Beyond the cap, candidates are every k-th distinct value by rank
    /// (the smallest always included), so x_min is found to within n / cap ranks. Samples
    /// with fewer candidates than the cap are scanned exactly as without it.
    std::size_t max_xmin_candidates = 1000;
};

struct PowerLawFit {
    double alpha = 0.0;           ///< MLE exponent, CSN eq. (3.1)
    double alpha_error = 0.0;     ///< standard error (alpha - 1)/sqrt(n_tail), CSN eq. (3.2)
    double xmin = 0.0;            ///< lower bound of the power-law tail (units of the data)
    double ks_distance = 0.0;     ///< max |S(x) - P(x)| over the tail
    std::size_t n_tail = 0;       ///< number of points with x >= x_min
    std::size_t n_total = 0;      ///< number of positive data points used
    double log_likelihood = 0.0;  ///< sum over the tail of ln p(x_i)
};

/// Fits a continuous power law (CSN section 3). Non-positive values are ignored.
/// x_min is scanned over the distinct data values leaving at least params.min_tail points
/// in the tail (thinned to params.max_xmin_candidates); the one with the smallest KS
/// distance wins (ties: the smaller x_min).
/// Throws granpipe::InputError if fewer than params.min_tail positive values are given.
PowerLawFit fit_power_law(std::span<const double> data, const PowerLawFitParams& params = {});

/// MLE alpha for a fixed x_min over a sorted-ascending tail (all x >= xmin).
double power_law_alpha_mle(std::span<const double> sorted_tail, double xmin);

/// Pointwise log-density ln p(x) of the continuous power law (x >= xmin).
double power_law_log_pdf(double x, double alpha, double xmin);

/// KS distance between the empirical CDF of a sorted tail and the power-law CDF
/// P(x) = 1 - (x/x_min)^(1-alpha).
double power_law_ks_distance(std::span<const double> sorted_tail, double alpha, double xmin);

void to_json(nlohmann::json& j, const PowerLawFit& f);
void from_json(const nlohmann::json& j, PowerLawFit& f);

}  // namespace granpipe::analysis
