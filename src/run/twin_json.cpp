#include "run/twin_json.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(DivergenceFit, analysis::Divergence, e_folding_steps)
GRANPIPE_JSON_FIELDS(TwinEnergies, a, b, plateau_e_kin_difference, plateau_e_kin_z,
                     same_within_2sigma, max_relative_e_kin_difference)
GRANPIPE_JSON_FIELDS(DensityCorrelation, time_s, correlation, time_below_half_s, mean_last_fifth)
GRANPIPE_JSON_FIELDS(TwinResult, scenario, seed, steps, epsilon, perturbed_grain_id, perturbation,
                     sample_every_steps, separation_definition, initial_separation,
                     final_separation, max_separation, divergence, energy, density_correlation)

}  // namespace granpipe
