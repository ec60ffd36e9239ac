// Ensemble statistics and two-sample tests; see ensemble.hpp.
#include "analysis/ensemble.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

EnsembleSummary ensemble_summary(std::span<const double> x) {
    EnsembleSummary s;
    s.n = x.size();
    s.mean = mean(x);
    s.stddev = stddev(x);
    s.standard_error = s.stddev / std::sqrt(static_cast<double>(s.n));
    return s;
}

TwoSampleTest welch_t_test(std::span<const double> a, std::span<const double> b,
                           double significance) {
    if (a.size() < 2 || b.size() < 2)
        throw InputError("welch_t_test: need at least 2 values per sample");
    const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
    const double va = variance(a) / na, vb = variance(b) / nb;
    TwoSampleTest t;
    t.significance = significance;
    const double se2 = va + vb;
    if (se2 <= 0.0) {
        t.statistic = mean(a) == mean(b) ? 0.0 : std::copysign(INFINITY, mean(a) - mean(b));
        t.p_value = mean(a) == mean(b) ? 1.0 : 0.0;
    } else {
        t.statistic = (mean(a) - mean(b)) / std::sqrt(se2);
        t.dof = se2 * se2 / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
        t.p_value = 2.0 * gsl_cdf_tdist_Q(std::fabs(t.statistic), t.dof);
    }
    t.different = t.p_value < significance;
    return t;
}

double kolmogorov_q(double lambda) {
    if (lambda < 1e-3) return 1.0;
    double sum = 0.0, sign = 1.0;
    for (int j = 1; j <= 200; ++j) {
        const double term = std::exp(-2.0 * j * j * lambda * lambda);
        sum += sign * term;
        if (term < 1e-16 * std::fabs(sum) || term < 1e-300) break;
        sign = -sign;
    }
    return std::clamp(2.0 * sum, 0.0, 1.0);
}

TwoSampleTest ks_two_sample(std::span<const double> a, std::span<const double> b,
                            double significance) {
    if (a.empty() || b.empty()) throw InputError("ks_two_sample: empty sample");
    std::vector<double> x(a.begin(), a.end()), y(b.begin(), b.end());
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
    std::size_t i = 0, j = 0;
    double d = 0.0;
    while (i < x.size() && j < y.size()) {
        const double v = std::min(x[i], y[j]);
        while (i < x.size() && x[i] == v) ++i;  // step over ties in both samples together
        while (j < y.size() && y[j] == v) ++j;
        d = std::max(d, std::fabs(static_cast<double>(i) / nx - static_cast<double>(j) / ny));
    }
    TwoSampleTest t;
    t.significance = significance;
    t.statistic = d;
    const double ne = nx * ny / (nx + ny);
    const double sq = std::sqrt(ne);
    t.p_value = kolmogorov_q((sq + 0.12 + 0.11 / sq) * d);
    t.different = t.p_value < significance;
    return t;
}

GRANPIPE_JSON_FIELDS(EnsembleSummary, n, mean, stddev, standard_error)

GRANPIPE_JSON_FIELDS(TwoSampleTest, statistic, dof, p_value, significance, different)

}  // namespace granpipe::analysis
