// The complete Clauset-Shalizi-Newman (SIAM Rev. 51, 661 (2009)) assessment of a claimed
// power-law distribution (e.g. distances between plugs): fit, bootstrap goodness of fit,
// Vuong tests against the exponential and the log-normal (non-nested), the truncated power
// law on [x_min, x_max] (distances in a periodic pipe are bounded by its length L), the
// likelihood-ratio test of a truncation (nested), and the range the tail spans: a power
// law over less than a decade is no evidence of one.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "analysis/power_law.hpp"
#include "analysis/power_law_gof.hpp"
#include "analysis/tail_models.hpp"
#include "analysis/truncation_test.hpp"
#include "analysis/vuong.hpp"

namespace granpipe::analysis {

struct PowerLawAnalysisParams {
    PowerLawFitParams fit;
    PowerLawGofParams gof;
    /// Upper bound of the support for the truncated power law, e.g. the pipe length L in m.
    /// If <= 0, the largest observation is used.
    double xmax = 0.0;
    /// Significance for the Vuong tests' verdicts (CSN use 0.1), and for the truncation test.
    double vuong_significance = 0.1;
    /// A tail spanning fewer decades than this (log10 of its largest value over x_min)
    /// cannot show a power law: the verdict is "insufficient_range".
    double min_decades = 1.0;
};

struct PowerLawAnalysis {
    PowerLawFit power_law;
    PowerLawGof goodness_of_fit;
    ExponentialTailFit exponential;
    LogNormalTailFit lognormal;
    TruncatedPowerLawFit truncated_power_law;
    VuongTest vs_exponential;           ///< model_a = power_law; R > 0 favours the power law
    VuongTest vs_lognormal;             ///< model_a = power_law
    TruncationTest truncated_vs_plain;  ///< nested: truncated at a free cut-off vs plain
    /// log10(largest tail value / x_min): how many decades the fitted tail spans.
    double tail_decades = 0.0;
    double min_decades = 1.0;  ///< the range the verdict asked for
    /// "rejected" (bootstrap p <= 0.1, on any range); else "insufficient_range" (the tail
    /// spans fewer than min_decades decades, whatever the other tests say); else CSN-style:
    /// "alternative_favoured" (an alternative wins a significant Vuong test),
    /// "power_law_favoured" (the power law wins both) or "plausible_but_not_unique".
    std::string verdict;
};

/// Runs the whole assessment. Throws granpipe::InputError if fewer than fit.min_tail
/// positive values are given.
PowerLawAnalysis analyze_power_law(std::span<const double> data,
                                   const PowerLawAnalysisParams& params = {});

void to_json(nlohmann::json& j, const PowerLawAnalysis& a);
void from_json(const nlohmann::json& j, PowerLawAnalysis& a);

}  // namespace granpipe::analysis
