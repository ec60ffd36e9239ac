// Logarithmically binned histogram of positive data (for plotting heavy-tailed
// distributions; never for fitting them: CSN, SIAM Rev. 51, 661 (2009), section 3.1).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct LogHistogram {
    std::vector<double> edges;    ///< n_bins + 1 geometric edges, edges[0] = min, last = max
    std::vector<double> centres;  ///< geometric bin centres sqrt(e_i e_{i+1})
    std::vector<std::size_t> counts;
    std::vector<double> density;  ///< counts / (n_used * bin width): integrates to 1
};

/// Bins the positive values of `data` into bins_per_decade geometric bins per decade
/// (default 10) between the smallest and largest positive value. Non-positive values are
/// ignored. An empty histogram is returned for fewer than two distinct positive values.
LogHistogram log_histogram(std::span<const double> data, double bins_per_decade = 10.0);

void to_json(nlohmann::json& j, const LogHistogram& h);
void from_json(const nlohmann::json& j, LogHistogram& h);

}  // namespace granpipe::analysis
