// Vuong's normalised likelihood-ratio test between two non-nested models fitted to the
// same data. Reference: Q. H. Vuong, Econometrica 57, 307 (1989); used for heavy tails by
// Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009), section 5.1, eqs. (5.1)-(5.4).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

namespace granpipe::analysis {

struct VuongTest {
    std::string model_a;                ///< first model (positive R favours it)
    std::string model_b;                ///< alternative
    double log_likelihood_ratio = 0.0;  ///< R = sum_i (ln p_a(x_i) - ln p_b(x_i))
    double sigma = 0.0;                 ///< std of the pointwise differences ln p_a - ln p_b
    double normalised_ratio = 0.0;      ///< R / (sigma sqrt(n)), asymptotically N(0, 1)
    double p_value = 1.0;               ///< two-sided: erfc(|R| / (sigma sqrt(2 n)))
    std::size_t n = 0;
    /// model_a or model_b if p_value < significance (default 0.1 as in CSN), else
    /// "inconclusive".
    std::string favoured;
};

/// Vuong test from the pointwise log-likelihoods of two models on the same n points.
VuongTest vuong_test(std::span<const double> loglik_a, std::span<const double> loglik_b,
                     std::string model_a, std::string model_b, double significance = 0.1);

void to_json(nlohmann::json& j, const VuongTest& t);
void from_json(const nlohmann::json& j, VuongTest& t);

}  // namespace granpipe::analysis
