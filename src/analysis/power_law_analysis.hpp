// The complete Clauset-Shalizi-Newman (SIAM Rev. 51, 661 (2009)) assessment of a claimed
// power-law distribution (e.g. distances between plugs): fit, bootstrap goodness of fit,
// Vuong tests against the exponential and the log-normal, and the truncated power law on
// [x_min, x_max] (distances in a periodic pipe are bounded by its length L).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "analysis/power_law.hpp"
#include "analysis/power_law_gof.hpp"
#include "analysis/tail_models.hpp"
#include "analysis/vuong.hpp"

namespace granpipe::analysis {

struct PowerLawAnalysisParams {
    PowerLawFitParams fit;
    PowerLawGofParams gof;
    /// Upper bound of the support for the truncated power law, e.g. the pipe length L in m.
    /// If <= 0, the largest observation is used.
    double xmax = 0.0;
    /// Significance for the Vuong tests' verdicts (CSN use 0.1).
    double vuong_significance = 0.1;
};

struct PowerLawAnalysis {
    PowerLawFit power_law;
    PowerLawGof goodness_of_fit;
    ExponentialTailFit exponential;
    LogNormalTailFit lognormal;
    TruncatedPowerLawFit truncated;
    VuongTest vs_exponential;      ///< model_a = power_law; R > 0 favours the power law
    VuongTest vs_lognormal;        ///< model_a = power_law
    VuongTest truncated_vs_plain;  ///< model_a = truncated_power_law, model_b = power_law
    /// CSN-style verdict: "rejected" (bootstrap p <= 0.1), "power_law_favoured",
    /// "alternative_favoured" (an alternative wins a significant Vuong test), or
    /// "plausible_but_not_unique" (not rejected, no significant LR verdict).
    std::string verdict;
};

/// Runs the whole assessment. Throws granpipe::InputError if fewer than fit.min_tail
/// positive values are given.
PowerLawAnalysis analyze_power_law(std::span<const double> data,
                                   const PowerLawAnalysisParams& params = {});

void to_json(nlohmann::json& j, const PowerLawAnalysis& a);

}  // namespace granpipe::analysis
