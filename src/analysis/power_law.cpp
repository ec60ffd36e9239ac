// Continuous power-law MLE with KS-optimal x_min; see power_law.hpp.
#include "analysis/power_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

/// KS distance of the tail sorted_log[k..] (logs of sorted data) against a power law with
/// x_min = exp(sorted_log[k]); stops early (returning a value > `abandon`) once the partial
/// supremum exceeds `abandon`, since the candidate can then no longer win the scan.
double ks_from_logs(std::span<const double> sorted_log, std::size_t k, double alpha,
                    double abandon) {
    const std::size_t m = sorted_log.size() - k;
    const double inv_m = 1.0 / static_cast<double>(m);
    const double lmin = sorted_log[k];
    double d = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        const double model = -std::expm1((1.0 - alpha) * (sorted_log[k + i] - lmin));
        const double lo = static_cast<double>(i) * inv_m;
        const double hi = static_cast<double>(i + 1) * inv_m;
        d = std::max(d, std::max(std::fabs(model - lo), std::fabs(hi - model)));
        if (d > abandon) return d;
    }
    return d;
}

}  // namespace

double power_law_alpha_mle(std::span<const double> sorted_tail, double xmin) {
    double s = 0.0;
    for (double x : sorted_tail) s += std::log(x / xmin);
    return 1.0 + static_cast<double>(sorted_tail.size()) / s;
}

double power_law_log_pdf(double x, double alpha, double xmin) {
    return std::log((alpha - 1.0) / xmin) - alpha * std::log(x / xmin);
}

double power_law_ks_distance(std::span<const double> sorted_tail, double alpha, double xmin) {
    std::vector<double> logs(sorted_tail.size());
    for (std::size_t i = 0; i < logs.size(); ++i) logs[i] = std::log(sorted_tail[i]);
    // The tail's first value need not equal xmin; prepend-free form: shift by ln xmin.
    const double lmin = std::log(xmin);
    const double inv_m = 1.0 / static_cast<double>(logs.size());
    double d = 0.0;
    for (std::size_t i = 0; i < logs.size(); ++i) {
        const double model = -std::expm1((1.0 - alpha) * (logs[i] - lmin));
        d = std::max(d, std::max(std::fabs(model - static_cast<double>(i) * inv_m),
                                 std::fabs(static_cast<double>(i + 1) * inv_m - model)));
    }
    return d;
}

PowerLawFit fit_power_law(std::span<const double> data, const PowerLawFitParams& params) {
    std::vector<double> x;
    x.reserve(data.size());
    for (double v : data)
        if (v > 0.0 && std::isfinite(v)) x.push_back(v);
    const std::size_t min_tail = std::max<std::size_t>(params.min_tail, 2);
    if (x.size() < min_tail)
        throw InputError("fit_power_law: " + std::to_string(x.size()) +
                         " positive values, need at least min_tail = " + std::to_string(min_tail));
    std::sort(x.begin(), x.end());
    const std::size_t n = x.size();
    std::vector<double> lx(n);
    for (std::size_t i = 0; i < n; ++i) lx[i] = std::log(x[i]);
    // Suffix sums of ln x give sum ln(x_i/x_min) over any tail in O(1).
    std::vector<double> suffix(n + 1, 0.0);
    for (std::size_t i = n; i-- > 0;) suffix[i] = suffix[i + 1] + lx[i];

    auto alpha_at = [&](std::size_t k) {
        const double m = static_cast<double>(n - k);
        return 1.0 + m / (suffix[k] - m * lx[k]);
    };

    PowerLawFit best;
    best.n_total = n;
    best.ks_distance = std::numeric_limits<double>::infinity();
    std::size_t best_k = 0;
    if (params.fixed_xmin > 0.0) {
        const auto it = std::lower_bound(x.begin(), x.end(), params.fixed_xmin);
        best_k = static_cast<std::size_t>(it - x.begin());
        if (n - best_k < 2) throw InputError("fit_power_law: fewer than 2 points above fixed_xmin");
        const std::span<const double> tail(x.data() + best_k, n - best_k);
        best.xmin = params.fixed_xmin;
        best.alpha = power_law_alpha_mle(tail, best.xmin);
        best.ks_distance = power_law_ks_distance(tail, best.alpha, best.xmin);
    } else {
        std::vector<std::size_t> candidates;  // first index of each distinct value
        for (std::size_t k = 0; k + min_tail <= n; ++k) {
            if (k == 0 || x[k] != x[k - 1]) candidates.push_back(k);
        }
        const std::size_t cap = params.max_xmin_candidates;
        const std::size_t stride =
            cap == 0 || candidates.size() <= cap ? 1 : (candidates.size() + cap - 1) / cap;
        for (std::size_t c = 0; c < candidates.size(); c += stride) {
            const std::size_t k = candidates[c];
            const double a = alpha_at(k);
            if (!std::isfinite(a)) continue;  // all tail values equal x_min
            const double d = ks_from_logs(lx, k, a, best.ks_distance);
            if (d < best.ks_distance) {
                best.ks_distance = d;
                best.alpha = a;
                best.xmin = x[k];
                best_k = k;
            }
        }
        if (!std::isfinite(best.ks_distance))
            throw InputError("fit_power_law: no admissible x_min (data nearly constant?)");
    }
    best.n_tail = n - best_k;
    best.alpha_error = (best.alpha - 1.0) / std::sqrt(static_cast<double>(best.n_tail));
    double ll = 0.0;
    for (std::size_t i = best_k; i < n; ++i) ll += power_law_log_pdf(x[i], best.alpha, best.xmin);
    best.log_likelihood = ll;
    return best;
}

GRANPIPE_JSON_FIELDS(PowerLawFit, alpha, alpha_error, xmin, ks_distance, n_tail, n_total,
                     log_likelihood)

}  // namespace granpipe::analysis
