// analysis.json "distances" (claim 6: distances between neighbouring plugs), and the
// set of distances with its fit that ensemble.json pools over seeds. docs/analysis.md,
// sections 8 and 11.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/log_histogram.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/sample_summary.hpp"
#include "run/result_section.hpp"

namespace granpipe {

/// Distances (m) with their log histogram and the CSN assessment of a power law.
struct DistanceSet {
    std::size_t n = 0;
    double pipe_length_m = 0.0;                           ///< the largest distance possible
    std::optional<std::vector<double>> values_m;          ///< absent when not kept
    std::optional<analysis::LogHistogram> log_histogram;  ///< given n >= 2
    Section<analysis::PowerLawAnalysis> fit;
};

/// How far apart the density samples used are, so that their distances are independent.
struct DistanceDecorrelation {
    std::string method;
    std::size_t lag_samples = 1;
    std::int64_t lag_steps = 0;
    bool reached = false;  ///< the autocorrelation fell below the level within the record
};

/// The assessment of a power law at one plug criterion of the scan, when one was made.
struct ScanFit {
    std::string verdict;
    double alpha = 0.0;
    double xmin_m = 0.0;
    std::size_t n_tail = 0;
    double tail_decades = 0.0;
    double bootstrap_p = 0.0;
    std::string vs_exponential;  ///< the model the likelihood ratio favours
    std::string vs_lognormal;
};

/// One plug criterion of the scan; in the file, one object with the fit's keys.
struct ScanRow {
    double dense_fraction = 0.0;
    double threshold = 0.0;
    double plugs_per_sample = 0.0;
    std::size_t n = 0;
    Section<ScanFit> fit;
};

struct ThresholdScan {
    std::size_t bootstrap = 0;  ///< replicates of each row's goodness of fit
    std::vector<ScanRow> rows;
};

struct DistancesSection : DistanceSet {
    DistanceDecorrelation decorrelation;
    std::size_t samples_used = 0;
    double threshold = 0.0;  ///< the plug criterion's area fraction
    analysis::SampleSummary summary_m;
    ThresholdScan threshold_scan;
};

void to_json(nlohmann::json& j, const DistanceSet& d);
void from_json(const nlohmann::json& j, DistanceSet& d);
void to_json(nlohmann::json& j, const DistanceDecorrelation& d);
void from_json(const nlohmann::json& j, DistanceDecorrelation& d);
void to_json(nlohmann::json& j, const ScanFit& f);
void from_json(const nlohmann::json& j, ScanFit& f);
void to_json(nlohmann::json& j, const ScanRow& r);
void from_json(const nlohmann::json& j, ScanRow& r);
void to_json(nlohmann::json& j, const ThresholdScan& s);
void from_json(const nlohmann::json& j, ThresholdScan& s);
void to_json(nlohmann::json& j, const DistancesSection& d);
void from_json(const nlohmann::json& j, DistancesSection& d);

}  // namespace granpipe
