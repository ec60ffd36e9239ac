// A sample described in a few numbers for a results file: its size, and the statistics
// that are defined for it (none for an empty sample; no spread for a single value where
// the spread is left out).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

namespace granpipe::analysis {

struct SampleSummary {
    std::size_t n = 0;
    std::optional<double> mean;
    std::optional<double> stddev;  ///< "std" in the file
    std::optional<double> median;
    std::optional<double> min;
    std::optional<double> max;
    std::optional<double> standard_error;  ///< stddev / sqrt(n), where given
};

/// n, and for n >= 1 the mean, std (0 for a single value), median, min and max.
SampleSummary summarise_sample(std::span<const double> x);

/// n, for n >= 1 the mean, median, min and max, for n >= 2 the std and standard error.
SampleSummary summarise_estimates(std::span<const double> x);

void to_json(nlohmann::json& j, const SampleSummary& s);
void from_json(const nlohmann::json& j, SampleSummary& s);

}  // namespace granpipe::analysis
