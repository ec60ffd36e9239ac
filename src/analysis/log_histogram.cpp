// Log-binned histogram; see log_histogram.hpp.
#include "analysis/log_histogram.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/json_record.hpp"

namespace granpipe::analysis {

LogHistogram log_histogram(std::span<const double> data, double bins_per_decade) {
    LogHistogram h;
    std::vector<double> x;
    for (double v : data)
        if (v > 0.0 && std::isfinite(v)) x.push_back(v);
    if (x.size() < 2) return h;
    const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
    const double lo = *lo_it, hi = *hi_it;
    if (!(hi > lo)) return h;
    const double decades = std::log10(hi / lo);
    const auto n_bins =
        static_cast<std::size_t>(std::max(1.0, std::ceil(decades * bins_per_decade)));
    const double dlog = decades / static_cast<double>(n_bins);
    h.edges.resize(n_bins + 1);
    for (std::size_t i = 0; i <= n_bins; ++i)
        h.edges[i] = lo * std::pow(10.0, dlog * static_cast<double>(i));
    h.edges.back() = hi;
    h.counts.assign(n_bins, 0);
    for (double v : x) {
        auto b = static_cast<std::size_t>(std::log10(v / lo) / dlog);
        b = std::min(b, n_bins - 1);
        // Guard against rounding at the edges.
        while (b > 0 && v < h.edges[b]) --b;
        while (b + 1 < n_bins && v >= h.edges[b + 1]) ++b;
        ++h.counts[b];
    }
    h.centres.resize(n_bins);
    h.density.resize(n_bins);
    for (std::size_t i = 0; i < n_bins; ++i) {
        h.centres[i] = std::sqrt(h.edges[i] * h.edges[i + 1]);
        h.density[i] = static_cast<double>(h.counts[i]) /
                       (static_cast<double>(x.size()) * (h.edges[i + 1] - h.edges[i]));
    }
    return h;
}

GRANPIPE_JSON_FIELDS(LogHistogram, edges, centres, counts, density)

}  // namespace granpipe::analysis
