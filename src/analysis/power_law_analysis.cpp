// Complete CSN power-law assessment; see power_law_analysis.hpp.
#include "analysis/power_law_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/json_record.hpp"

namespace granpipe::analysis {

PowerLawAnalysis analyze_power_law(std::span<const double> data,
                                   const PowerLawAnalysisParams& params) {
    PowerLawAnalysis a;
    a.power_law = fit_power_law(data, params.fit);
    a.goodness_of_fit = power_law_goodness_of_fit(data, a.power_law, params.fit, params.gof);

    const double xmin = a.power_law.xmin;
    std::vector<double> tail;
    for (double v : data)
        if (v >= xmin && std::isfinite(v)) tail.push_back(v);
    std::sort(tail.begin(), tail.end());

    a.exponential = fit_exponential_tail(tail, xmin);
    a.lognormal = fit_lognormal_tail(tail, xmin);
    const double xmax = params.xmax > 0.0 ? std::max(params.xmax, tail.back()) : tail.back();
    a.truncated_power_law = fit_truncated_power_law(tail, xmin, xmax * (1.0 + 1e-12));

    std::vector<double> l_pl(tail.size()), l_exp(tail.size()), l_ln(tail.size());
    for (std::size_t i = 0; i < tail.size(); ++i) {
        l_pl[i] = power_law_log_pdf(tail[i], a.power_law.alpha, xmin);
        l_exp[i] = exponential_tail_log_pdf(tail[i], a.exponential, xmin);
        l_ln[i] = lognormal_tail_log_pdf(tail[i], a.lognormal, xmin);
    }
    const double sig = params.vuong_significance;
    a.vs_exponential = vuong_test(l_pl, l_exp, "power_law", "exponential", sig);
    a.vs_lognormal = vuong_test(l_pl, l_ln, "power_law", "lognormal", sig);
    a.truncated_vs_plain = truncation_test(tail, xmin, sig);
    a.tail_decades = std::log10(tail.back() / xmin);
    a.min_decades = params.min_decades;

    // A rejection holds on any range (the bootstrap knows the tail's size); anything else
    // needs a tail long enough to tell a power law from a bend.
    if (a.goodness_of_fit.rejected) {
        a.verdict = "rejected";
    } else if (a.tail_decades < params.min_decades) {
        a.verdict = "insufficient_range";
    } else if (a.vs_exponential.favoured == "exponential" ||
               a.vs_lognormal.favoured == "lognormal") {
        a.verdict = "alternative_favoured";
    } else if (a.vs_exponential.favoured == "power_law" && a.vs_lognormal.favoured == "power_law") {
        a.verdict = "power_law_favoured";
    } else {
        a.verdict = "plausible_but_not_unique";
    }
    return a;
}

GRANPIPE_JSON_FIELDS(PowerLawAnalysis, power_law, goodness_of_fit, exponential, lognormal,
                     truncated_power_law, vs_exponential, vs_lognormal, truncated_vs_plain,
                     tail_decades, min_decades, verdict)

}  // namespace granpipe::analysis
