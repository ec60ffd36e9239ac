// Goodness of fit of a power-law tail by the semi-parametric bootstrap of CSN section 4.1
// (Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009)).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>

#include "analysis/power_law.hpp"

namespace granpipe::analysis {

struct PowerLawGofParams {
    /// Number of synthetic data sets. CSN: 2500 for p to within 0.01; 1000 (default) gives
    /// p to about +-0.016. Tests use fewer for speed.
    std::size_t n_bootstrap = 1000;
    std::uint64_t seed = 20090661;  ///< seeds granpipe::Random; replicate i uses seed + i
    /// p <= this rejects the power-law hypothesis (CSN: 0.1).
    double reject_p = 0.1;
};

struct PowerLawGof {
    double p_value = 0.0;        ///< fraction of synthetic sets with KS distance >= observed
    double p_value_error = 0.0;  ///< binomial standard error sqrt(p(1-p)/n_bootstrap)
    std::size_t n_bootstrap = 0;
    bool rejected = false;  ///< p_value <= reject_p
};

/// Semi-parametric bootstrap: each synthetic set has the size n_total of the data; each
/// point is, with probability n_tail/n_total, drawn from the fitted power law above x_min,
/// otherwise drawn uniformly from the observed values below x_min. Each synthetic set is
/// refitted with the full procedure (x_min scan with the same fit_params), and its KS
/// distance compared with fit.ks_distance. Replicates are seeded independently, so the
/// result does not depend on the number of OpenMP threads.
PowerLawGof power_law_goodness_of_fit(std::span<const double> data, const PowerLawFit& fit,
                                      const PowerLawFitParams& fit_params = {},
                                      const PowerLawGofParams& params = {});

void to_json(nlohmann::json& j, const PowerLawGof& g);
void from_json(const nlohmann::json& j, PowerLawGof& g);

}  // namespace granpipe::analysis
