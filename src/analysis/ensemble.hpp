// Statistics across independent runs (seeds): mean and standard error, Welch's t-test for
// two means (B. L. Welch, Biometrika 34, 28 (1947); GSL Student t distribution) and the
// two-sample Kolmogorov-Smirnov test (asymptotic distribution with Stephens' small-sample
// correction, M. A. Stephens, J. R. Stat. Soc. B 32, 115 (1970); Numerical Recipes 14.3).
#pragma once

#include <nlohmann/json.hpp>
#include <span>

namespace granpipe::analysis {

struct EnsembleSummary {
    std::size_t n = 0;
    double mean = 0.0;
    double stddev = 0.0;
    double standard_error = 0.0;  ///< stddev / sqrt(n): runs are independent
};

EnsembleSummary ensemble_summary(std::span<const double> x);

struct TwoSampleTest {
    double statistic = 0.0;  ///< t (Welch) or D (KS)
    double dof = 0.0;        ///< Welch-Satterthwaite degrees of freedom (0 for KS)
    double p_value = 1.0;    ///< two-sided
    double significance = 0.01;
    bool different = false;  ///< p_value < significance (default 0.01)
};

/// Welch's unequal-variance t-test; needs n >= 2 in each sample.
TwoSampleTest welch_t_test(std::span<const double> a, std::span<const double> b,
                           double significance = 0.01);

/// Two-sample KS test, D = sup |F_a - F_b| (ties handled), p from the Kolmogorov
/// distribution Q_KS((sqrt(Ne) + 0.12 + 0.11/sqrt(Ne)) D), Ne = n_a n_b / (n_a + n_b).
TwoSampleTest ks_two_sample(std::span<const double> a, std::span<const double> b,
                            double significance = 0.01);

/// Kolmogorov survival function Q_KS(lambda) = 2 sum_{j>=1} (-1)^{j-1} exp(-2 j^2 lambda^2).
double kolmogorov_q(double lambda);

void to_json(nlohmann::json& j, const EnsembleSummary& s);
void from_json(const nlohmann::json& j, EnsembleSummary& s);
void to_json(nlohmann::json& j, const TwoSampleTest& t);
void from_json(const nlohmann::json& j, TwoSampleTest& t);

}  // namespace granpipe::analysis
