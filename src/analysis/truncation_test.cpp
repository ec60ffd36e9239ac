// Likelihood-ratio test for a truncated power-law tail; see truncation_test.hpp.
#include "analysis/truncation_test.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/json_record.hpp"
#include "analysis/power_law.hpp"
#include "analysis/tail_models.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

TruncationTest truncation_test(std::span<const double> tail, double xmin, double significance) {
    if (tail.size() < 2 || !(xmin > 0.0))
        throw InputError("truncation_test: need at least 2 tail values and x_min > 0");
    std::vector<double> sorted(tail.begin(), tail.end());
    std::sort(sorted.begin(), sorted.end());
    if (!(sorted.front() >= xmin))
        throw InputError("truncation_test: a tail value lies below x_min");
    if (!(sorted.back() > xmin)) throw InputError("truncation_test: every tail value equals x_min");
    TruncationTest t;
    t.n = sorted.size();
    t.significance = significance;
    t.alpha_plain = power_law_alpha_mle(sorted, xmin);
    double ll_plain = 0.0;
    for (double x : sorted) ll_plain += power_law_log_pdf(x, t.alpha_plain, xmin);
    t.x_cut = sorted.back();
    const TruncatedPowerLawFit tr = fit_truncated_power_law(sorted, xmin, t.x_cut);
    t.alpha_truncated = tr.alpha;
    // R >= 0 in exact arithmetic (the truncated density exceeds the plain one at every
    // point for the plain exponent); clamp the minimiser's last digits.
    t.log_likelihood_ratio = std::max(0.0, tr.log_likelihood - ll_plain);
    t.p_value = std::exp(-t.log_likelihood_ratio);
    t.favoured = t.p_value < significance ? t.model_full : t.model_nested;
    return t;
}

namespace {

template <typename J, typename T, typename Field>
void truncation_fields(J& j, T& t, Field field) {
    field(j, "model_full", t.model_full);
    field(j, "model_nested", t.model_nested);
    field(j, "n", t.n);
    field(j, "alpha_plain", t.alpha_plain);
    field(j, "alpha_truncated", t.alpha_truncated);
    field(j, "x_cut", t.x_cut);
    field(j, "log_likelihood_ratio", t.log_likelihood_ratio);
    field(j, "p_value", t.p_value);
    field(j, "significance", t.significance);
    field(j, "favoured", t.favoured);
}

}  // namespace

void to_json(nlohmann::json& j, const TruncationTest& t) {
    j = nlohmann::json::object();
    truncation_fields(j, t, json_record::Put{});
    j["statistic_2r"] = 2.0 * t.log_likelihood_ratio;
    j["test"] =
        "likelihood ratio of nested models: power law truncated at the largest tail value (the "
        "cut-off's MLE) against the plain power law; p = exp(-R), the exact null law for a known "
        "exponent (2R ~ chi^2, 2 dof)";
}

void from_json(const nlohmann::json& j, TruncationTest& t) {
    truncation_fields(j, t, json_record::Get{});
}

}  // namespace granpipe::analysis
