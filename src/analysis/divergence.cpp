// Twin-run divergence; see divergence.hpp.
#include "analysis/divergence.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

Divergence fit_divergence(std::span<const double> time_s, std::span<const double> d,
                          const DivergenceParams& params) {
    if (time_s.size() != d.size()) throw InputError("fit_divergence: time and d differ in length");
    std::vector<double> t, ld, dv;
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i] > 0.0 && std::isfinite(d[i])) {
            t.push_back(time_s[i]);
            dv.push_back(d[i]);
            ld.push_back(std::log(d[i]));
        }
    const std::size_t n = dv.size();
    if (n < 8) throw InputError("fit_divergence: need at least 8 positive separations");
    Divergence r;
    const auto nf = std::max<std::size_t>(
        3, static_cast<std::size_t>(params.floor_fraction * static_cast<double>(n)));
    const auto ns = std::max<std::size_t>(
        3, static_cast<std::size_t>(params.saturation_fraction * static_cast<double>(n)));
    r.floor = median(std::span(dv).first(std::min(nf, n)));
    r.saturation = median(std::span(dv).last(std::min(ns, n)));
    std::size_t lo = 0, hi = n;  // [lo, hi)
    if (params.t_hi_s > params.t_lo_s) {
        r.range_method = "given";
        while (lo < n && t[lo] < params.t_lo_s) ++lo;
        hi = lo;
        while (hi < n && t[hi] <= params.t_hi_s) ++hi;
    } else {
        r.range_method = "automatic";
        while (lo < n && dv[lo] <= params.floor_factor * r.floor) ++lo;
        hi = lo;
        while (hi < n && dv[hi] <= params.saturation_ratio * r.saturation) ++hi;
    }
    if (hi < lo + 3) throw InputError("fit_divergence: fewer than 3 points in the fit range");
    r.fit = fit_line(std::span(t).subspan(lo, hi - lo), std::span(ld).subspan(lo, hi - lo));
    r.rate_per_s = r.fit.slope;
    r.rate_error_per_s = r.fit.slope_error;
    r.t_lo_s = t[lo];
    r.t_hi_s = t[hi - 1];
    r.e_folds = ld[hi - 1] - ld[lo];
    r.range_ok = hi - lo >= 5 && r.e_folds >= 1.0;
    return r;
}

std::vector<double> field_correlation(const DensitySeries& a, const DensitySeries& b) {
    if (a.n_samples() != b.n_samples())
        throw InputError("field_correlation: different sample counts");
    std::vector<double> r(a.n_samples());
    for (std::size_t k = 0; k < r.size(); ++k) {
        if (a.phi[k].size() != b.phi[k].size())
            throw InputError("field_correlation: different bin counts");
        r[k] = pearson_correlation(a.phi[k], b.phi[k]);
    }
    return r;
}

std::vector<double> field_distance(const DensitySeries& a, const DensitySeries& b) {
    if (a.n_samples() != b.n_samples()) throw InputError("field_distance: different sample counts");
    std::vector<double> r(a.n_samples());
    for (std::size_t k = 0; k < r.size(); ++k) {
        if (a.phi[k].size() != b.phi[k].size() || a.phi[k].empty())
            throw InputError("field_distance: different or zero bin counts");
        double s = 0.0;
        for (std::size_t i = 0; i < a.phi[k].size(); ++i)
            s += (a.phi[k][i] - b.phi[k][i]) * (a.phi[k][i] - b.phi[k][i]);
        r[k] = std::sqrt(s / static_cast<double>(a.phi[k].size()));
    }
    return r;
}

GRANPIPE_JSON_FIELDS(Divergence, rate_per_s, rate_error_per_s, t_lo_s, t_hi_s, floor, saturation,
                     e_folds, range_ok, range_method, fit)

}  // namespace granpipe::analysis
