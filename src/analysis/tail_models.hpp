// Alternative models for a heavy tail x >= x_min, each fitted by maximum likelihood on the
// tail only (as CSN section 5 requires for the likelihood-ratio tests):
//  - shifted exponential  p(x) = lambda exp(-lambda (x - x_min));
//  - log-normal truncated at x_min, p(x) = N(ln x; mu, sigma) / (x S(x_min)), with
//    S(x_min) = erfc((ln x_min - mu)/(sigma sqrt 2))/2, fitted by GSL Nelder-Mead;
//  - power law truncated to [x_min, x_max], p(x) = x^(-alpha) / Z(alpha), alpha any real,
//    fitted by GSL Brent minimisation (the log-likelihood is concave in alpha).
// Reference: Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009), table 2.1 and section 5.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct ExponentialTailFit {
    double rate = 0.0;  ///< lambda = 1/mean(x - x_min), inverse units of x
    double log_likelihood = 0.0;
};

struct LogNormalTailFit {
    double mu = 0.0;     ///< location of ln x
    double sigma = 0.0;  ///< scale of ln x (> 0)
    double log_likelihood = 0.0;
    bool converged = false;
};

struct TruncatedPowerLawFit {
    double alpha = 0.0;
    double alpha_error = 0.0;  ///< from the curvature of the log-likelihood (Fisher information)
    double xmin = 0.0;
    double xmax = 0.0;
    double ks_distance = 0.0;
    double log_likelihood = 0.0;
    bool converged = false;
};

ExponentialTailFit fit_exponential_tail(std::span<const double> tail, double xmin);
double exponential_tail_log_pdf(double x, const ExponentialTailFit& f, double xmin);

LogNormalTailFit fit_lognormal_tail(std::span<const double> tail, double xmin);
double lognormal_tail_log_pdf(double x, const LogNormalTailFit& f, double xmin);

/// `tail` values must all lie in [xmin, xmax] (throws granpipe::InputError otherwise).
TruncatedPowerLawFit fit_truncated_power_law(std::span<const double> tail, double xmin,
                                             double xmax);
double truncated_power_law_log_pdf(double x, double alpha, double xmin, double xmax);

void to_json(nlohmann::json& j, const ExponentialTailFit& f);
void from_json(const nlohmann::json& j, ExponentialTailFit& f);
void to_json(nlohmann::json& j, const LogNormalTailFit& f);
void from_json(const nlohmann::json& j, LogNormalTailFit& f);
void to_json(nlohmann::json& j, const TruncatedPowerLawFit& f);
void from_json(const nlohmann::json& j, TruncatedPowerLawFit& f);

}  // namespace granpipe::analysis
