// Plug detection in a periodic profile; see plugs.hpp.
#include "analysis/plugs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

/// A run of bins in unwrapped indices [begin, end) (end may exceed nb).
struct Run {
    std::size_t begin;
    std::size_t end;
};

Plug make_plug(std::span<const double> phi, double w, std::size_t begin, std::size_t end,
               const PlugParams& params) {
    const std::size_t nb = phi.size();
    const double L = w * static_cast<double>(nb);
    Plug p;
    p.first_bin = begin % nb;
    p.n_bins = end - begin;
    double mass = 0.0, moment = 0.0;
    for (std::size_t u = begin; u < end; ++u) {
        const double v = phi[u % nb];
        mass += v;
        moment += v * (static_cast<double>(u) + 0.5) * w;  // unwrapped: contiguous run
    }
    const double centre = mass > 0.0 ? moment / mass : 0.5 * (static_cast<double>(begin + end)) * w;
    p.centre_m = wrap_periodic(centre, L);
    p.length_m = static_cast<double>(p.n_bins) * w;
    p.line_density_m = mass * w;
    p.mean_phi = mass / static_cast<double>(p.n_bins);
    p.area_m2 = params.pipe_width_m > 0.0 ? p.line_density_m * params.pipe_width_m : 0.0;
    p.grains = (p.area_m2 > 0.0 && params.grain_radius_m > 0.0)
                   ? p.area_m2 / (std::numbers::pi * params.grain_radius_m * params.grain_radius_m)
                   : 0.0;
    return p;
}

}  // namespace

double dense_packing_fraction(double free_width_m, double mean_radius_m,
                              double mean_square_radius_m2) {
    if (!(mean_radius_m > 0.0) || !(free_width_m >= 2.0 * mean_radius_m) ||
        !(mean_square_radius_m2 > 0.0))
        throw InputError("dense_packing_fraction: need a free width of at least one diameter");
    const double lanes = std::floor(free_width_m / (2.0 * mean_radius_m));
    return lanes * std::numbers::pi * mean_square_radius_m2 / (2.0 * mean_radius_m * free_width_m);
}

PlugParams dense_plug_params(double free_width_m, double mean_radius_m,
                             double mean_square_radius_m2, double bin_width_m,
                             double dense_fraction, double min_diameters) {
    if (!(bin_width_m > 0.0)) throw InputError("dense_plug_params: bin width must be > 0");
    PlugParams p;
    p.threshold =
        dense_fraction * dense_packing_fraction(free_width_m, mean_radius_m, mean_square_radius_m2);
    // A plug of exactly min_diameters diameters must not fall one bin short by round-off.
    const double bins = min_diameters * 2.0 * mean_radius_m / bin_width_m;
    p.min_bins = static_cast<std::size_t>(std::max(1.0, std::ceil(bins - 1e-9)));
    p.pipe_width_m = free_width_m;
    p.grain_radius_m = mean_radius_m;
    return p;
}

std::vector<Plug> find_plugs(std::span<const double> phi, double bin_width_m,
                             const PlugParams& params) {
    const std::size_t nb = phi.size();
    if (nb == 0) return {};
    if (!(bin_width_m > 0.0)) throw InputError("find_plugs: bin width must be > 0");
    double threshold = params.threshold;
    if (params.relative_threshold > 0.0) threshold = params.relative_threshold * mean(phi);
    std::vector<bool> dense(nb);
    std::size_t n_dense = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        dense[b] = phi[b] >= threshold;
        n_dense += dense[b] ? 1 : 0;
    }
    std::vector<Plug> plugs;
    if (n_dense == 0) return plugs;
    if (n_dense == nb) {
        Plug p = make_plug(phi, bin_width_m, 0, nb, params);
        p.centre_m = 0.5 * bin_width_m * static_cast<double>(nb);
        plugs.push_back(p);
        return plugs;
    }
    // Start the scan just after a non-dense bin, so no run crosses the scan's start.
    std::size_t s0 = 0;
    while (dense[s0]) ++s0;
    std::vector<Run> runs;
    for (std::size_t u = s0 + 1; u <= s0 + nb; ++u) {
        if (!dense[u % nb]) continue;
        if (!runs.empty() && runs.back().end == u) {
            runs.back().end = u + 1;
        } else {
            runs.push_back({u, u + 1});
        }
    }
    // Merge runs separated by short gaps, including the gap across the scan's start.
    std::vector<Run> merged;
    for (const Run& r : runs) {
        if (!merged.empty() && r.begin - merged.back().end <= params.merge_gap_bins) {
            merged.back().end = r.end;
        } else {
            merged.push_back(r);
        }
    }
    {
        const std::size_t wrap_gap = merged.front().begin + nb - merged.back().end;
        if (wrap_gap <= params.merge_gap_bins) {
            if (merged.size() == 1) {
                // One run whose ends meet across a short gap: the whole pipe is one plug.
                merged.front() = {merged.front().begin, merged.front().begin + nb};
            } else {
                // Join the last run with the first one across the seam (unwrapped indices).
                merged.front() = {merged.back().begin, merged.front().end + nb};
                merged.pop_back();
            }
        }
    }
    for (const Run& r : merged) {
        const std::size_t len = r.end - r.begin;
        if (len >= std::max<std::size_t>(params.min_bins, 1))
            plugs.push_back(
                make_plug(phi, bin_width_m, r.begin, std::min(r.end, r.begin + nb), params));
    }
    std::sort(plugs.begin(), plugs.end(),
              [](const Plug& a, const Plug& b) { return a.centre_m < b.centre_m; });
    return plugs;
}

std::vector<double> plug_distances(std::span<const Plug> plugs, double pipe_length_m) {
    std::vector<double> c;
    for (const Plug& p : plugs) c.push_back(wrap_periodic(p.centre_m, pipe_length_m));
    if (c.size() < 2) return {};
    std::sort(c.begin(), c.end());
    std::vector<double> d(c.size());
    for (std::size_t i = 0; i + 1 < c.size(); ++i) d[i] = c[i + 1] - c[i];
    d.back() = c.front() + pipe_length_m - c.back();
    return d;
}

GRANPIPE_JSON_FIELDS(PlugParams, threshold, relative_threshold, merge_gap_bins, min_bins,
                     pipe_width_m, grain_radius_m)

GRANPIPE_JSON_FIELDS(Plug, first_bin, n_bins, centre_m, length_m, line_density_m, area_m2, grains,
                     mean_phi)

}  // namespace granpipe::analysis
