// Does a power-law tail end sooner than a power law would? The likelihood-ratio test of the
// plain power law on [x_min, inf) against the power law truncated at a free cut-off x_c,
// which nests it (x_c = inf).
//
// The two models are nested, so Vuong's test for non-nested models does not apply: the
// pointwise log-likelihood differences of the two fits are nearly constant, their spread
// nearly zero, and the normalised ratio huge whatever the data (pure Pareto samples came
// out "truncated" at p ~ 1e-6). For nested models the likelihood ratio itself is the
// statistic (Wilks 1938; Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009), section 5
// and appendix C), with its null distribution taken from the nested parameter. Here that
// parameter is not regular: x_c = inf lies on the boundary of its range, and x_c bounds the
// support, so its maximum-likelihood estimate is the largest observation X_(n) and the
// chi^2 law of Wilks does not hold. For a known exponent the law is exact: the ratio of the
// two densities is 1 / F(X_(n)), F the power law's CDF, so R = -n ln F(X_(n)); F(X_(n)) is
// the largest of n uniform variates, F(X_(n))^n is uniform, and R is exponential with mean
// 1 (2R ~ chi^2 with 2 degrees of freedom), p = exp(-R). Refitting the exponent under each
// model changes R by O((ln n)^2 / n); tests/analysis/test_power_law.cpp checks the false
// alarm rate on Pareto samples. (Testing for truncation through the largest observations:
// Aban, Meerschaert & Panorska, J. Am. Stat. Assoc. 101, 270 (2006).)
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

namespace granpipe::analysis {

struct TruncationTest {
    std::string model_full = "truncated_power_law";
    std::string model_nested = "power_law";
    std::size_t n = 0;
    double alpha_plain = 0.0;      ///< MLE exponent of the plain power law on the tail
    double alpha_truncated = 0.0;  ///< MLE exponent of the power law truncated at x_cut
    double x_cut = 0.0;            ///< MLE of the cut-off: the largest tail value
    /// R = ln L(truncated, alpha_truncated, x_cut) - ln L(plain, alpha_plain) >= 0.
    double log_likelihood_ratio = 0.0;
    double p_value = 1.0;  ///< exp(-R) = P(chi^2_2 >= 2R) under the plain power law
    double significance = 0.1;
    /// "truncated_power_law" if p_value < significance, else "power_law" (the nested model
    /// suffices).
    std::string favoured;
};

/// The test on a tail (all values >= xmin > 0, at least 2 of them, not all equal).
/// Throws granpipe::InputError otherwise.
TruncationTest truncation_test(std::span<const double> tail, double xmin,
                               double significance = 0.1);

void to_json(nlohmann::json& j, const TruncationTest& t);
void from_json(const nlohmann::json& j, TruncationTest& t);

}  // namespace granpipe::analysis
