// `granpipe ensemble` and `granpipe compare`: independent seeds of one scenario, run in
// parallel, each analysed (analysis.json), then pooled (ensemble.json, which also records
// the scenario's every key and the granpipe version): means with
// standard errors across seeds (independent, so SE = std/sqrt(n)), distances between
// plugs pooled over seeds for one CSN fit, time spectra averaged over seeds. Two
// ensembles are compared observable by observable (Welch t on per-seed values, KS on
// the pooled distances), with a Bonferroni-corrected family-wise verdict.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "run/analysis_report.hpp"
#include "run/compare_json.hpp"
#include "run/ensemble_json.hpp"
#include "scenario/config.hpp"

namespace granpipe {

struct EnsembleRequest {
    Config config;                    ///< the scenario; scenario.seed is replaced per run
    std::filesystem::path directory;  ///< created: seed-<S>/ per seed, ensemble.json, figures/
    std::size_t seeds = 16;
    std::uint64_t first_seed = 1;  ///< seeds first_seed .. first_seed + seeds - 1
    std::size_t jobs = 2;          ///< runs in parallel
    AnalysisOptions per_seed;      ///< analysis of each seed (fewer bootstrap replicates)
    AnalysisOptions pooled;        ///< the pooled power-law fit
    bool figures = true;           ///< pooled figures in DIR/figures
    bool quiet = false;
};

/// The largest seed, as scenario.seed's (docs/config.md: above 2^63 - 1 a scenario file
/// holds it as a string of digits).
inline constexpr std::uint64_t kLargestEnsembleSeed = std::numeric_limits<std::uint64_t>::max();

/// Throws InputError unless seeds >= 1 and every seed first_seed .. first_seed + seeds - 1
/// lies in 0 .. kLargestEnsembleSeed.
void check_ensemble_seeds(std::uint64_t first_seed, std::size_t seeds);

/// Runs, analyses and pools; writes and returns DIR/ensemble.json.
EnsembleResult run_ensemble(const EnsembleRequest& request);

/// Pools the seeds' analyses (the part of run_ensemble after the runs). A seed lacks an
/// observable when its section is not available or the value is not finite.
EnsembleResult pool_analyses(const std::vector<AnalysisReport>& analyses,
                             const AnalysisOptions& pooled);

/// Compares two ensembles; `significance` is the family-wise level, split over the tests
/// made (Bonferroni). The result's "different" is true when an observable differs
/// significantly ("differing"); "differences" records what differs between the two
/// sides: "config" (every scenario key, "key" -> {"a", "b"}; null, with
/// "config_not_recorded_by", if a side's ensemble.json has no config), "seeds",
/// "granpipe_version" and "measured" (= "differing").
ComparisonResult compare_ensembles(const EnsembleResult& a, const EnsembleResult& b,
                                   double significance = 0.05);

}  // namespace granpipe
