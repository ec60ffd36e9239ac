// Vuong likelihood-ratio test; see vuong.hpp.
#include "analysis/vuong.hpp"

#include <cmath>
#include <vector>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

VuongTest vuong_test(std::span<const double> loglik_a, std::span<const double> loglik_b,
                     std::string model_a, std::string model_b, double significance) {
    if (loglik_a.size() != loglik_b.size() || loglik_a.size() < 2)
        throw InputError("vuong_test: need two equally long log-likelihood arrays, n >= 2");
    const std::size_t n = loglik_a.size();
    VuongTest t;
    t.model_a = std::move(model_a);
    t.model_b = std::move(model_b);
    t.n = n;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += loglik_a[i] - loglik_b[i];
    const double m = sum / static_cast<double>(n);
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = loglik_a[i] - loglik_b[i] - m;
        ss += d * d;
    }
    t.log_likelihood_ratio = sum;
    t.sigma = std::sqrt(ss / static_cast<double>(n));  // CSN eq. (5.3): divisor n
    const double rn = std::sqrt(static_cast<double>(n));
    if (t.sigma > 0.0) {
        t.normalised_ratio = sum / (t.sigma * rn);
        t.p_value = std::erfc(std::fabs(sum) / (t.sigma * std::sqrt(2.0 * static_cast<double>(n))));
    } else {
        t.normalised_ratio = 0.0;
        t.p_value = 1.0;  // identical models on these data
    }
    t.favoured = t.p_value < significance ? (sum > 0.0 ? t.model_a : t.model_b) : "inconclusive";
    return t;
}

GRANPIPE_JSON_FIELDS(VuongTest, model_a, model_b, log_likelihood_ratio, sigma, normalised_ratio,
                     p_value, n, favoured)

}  // namespace granpipe::analysis
