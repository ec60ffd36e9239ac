#include "analysis/sample_summary.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"

namespace granpipe::analysis {

namespace {

/// n, and the mean, median, min and max of a sample that is not empty.
SampleSummary location_of(std::span<const double> x) {
    SampleSummary s;
    s.n = x.size();
    if (x.empty()) return s;
    s.mean = analysis::mean(x);
    s.median = analysis::median(x);
    s.min = *std::min_element(x.begin(), x.end());
    s.max = *std::max_element(x.begin(), x.end());
    return s;
}

template <typename J, typename S, typename Field>
void summary_fields(J& j, S& s, Field field) {
    field(j, "n", s.n);
    field(j, "mean", s.mean);
    field(j, "std", s.stddev);
    field(j, "median", s.median);
    field(j, "min", s.min);
    field(j, "max", s.max);
    field(j, "standard_error", s.standard_error);
}

}  // namespace

SampleSummary summarise_sample(std::span<const double> x) {
    SampleSummary s = location_of(x);
    if (!x.empty()) s.stddev = x.size() > 1 ? stddev(x) : 0.0;
    return s;
}

SampleSummary summarise_estimates(std::span<const double> x) {
    SampleSummary s = location_of(x);
    if (x.size() >= 2) {
        s.stddev = stddev(x);
        s.standard_error = *s.stddev / std::sqrt(static_cast<double>(x.size()));
    }
    return s;
}

void to_json(nlohmann::json& j, const SampleSummary& s) {
    j = nlohmann::json::object();
    summary_fields(j, s, json_record::Put{});
}

void from_json(const nlohmann::json& j, SampleSummary& s) {
    summary_fields(j, s, json_record::Get{});
}

}  // namespace granpipe::analysis
