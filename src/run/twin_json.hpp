// twin.json as a struct: the twin runs' separation, its growth rate, and how alike their
// energy histories and density fields stay (docs/analysis.md, section 10).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/divergence.hpp"
#include "analysis/transition.hpp"
#include "run/result_section.hpp"

namespace granpipe {

/// The exponential growth of the separation (a largest-Lyapunov estimate).
struct DivergenceFit : analysis::Divergence {
    double e_folding_steps = 0.0;  ///< 1 / (lambda dt); 0 without growth
};

/// The two energy histories: each run's transition, their plateaus compared.
struct TwinEnergies {
    Section<analysis::Transition> a;
    Section<analysis::Transition> b;
    std::optional<double> plateau_e_kin_difference;  ///< J; given both transitions
    std::optional<double> plateau_e_kin_z;           ///< in standard errors
    std::optional<bool> same_within_2sigma;
    double max_relative_e_kin_difference = 0.0;  ///< over the samples of both
};

/// Pearson r of the two density fields, sample by sample.
struct DensityCorrelation {
    std::vector<double> time_s;
    std::vector<double> correlation;
    double time_below_half_s = 0.0;  ///< the first time r < 0.5; NaN (null) if never
    double mean_last_fifth = 0.0;    ///< NaN (null) without a finite r there
};

struct TwinResult {
    std::string scenario;
    std::uint64_t seed = 0;
    std::int64_t steps = 0;
    double epsilon = 0.0;  ///< the displacement, in units of R
    std::size_t perturbed_grain_id = 0;
    std::string perturbation;
    std::int64_t sample_every_steps = 0;
    std::string separation_definition;
    double initial_separation = 0.0;
    double final_separation = 0.0;
    double max_separation = 0.0;
    Section<DivergenceFit> divergence;
    TwinEnergies energy;
    Section<DensityCorrelation> density_correlation;
};

void to_json(nlohmann::json& j, const DivergenceFit& d);
void from_json(const nlohmann::json& j, DivergenceFit& d);
void to_json(nlohmann::json& j, const TwinEnergies& e);
void from_json(const nlohmann::json& j, TwinEnergies& e);
void to_json(nlohmann::json& j, const DensityCorrelation& d);
void from_json(const nlohmann::json& j, DensityCorrelation& d);
void to_json(nlohmann::json& j, const TwinResult& t);
void from_json(const nlohmann::json& j, TwinResult& t);

}  // namespace granpipe
