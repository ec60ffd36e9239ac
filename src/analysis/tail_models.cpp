// Alternative tail models (exponential, truncated log-normal, truncated power law); see
// tail_models.hpp.
#include "analysis/tail_models.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_sf_erf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

void require_tail(std::span<const double> tail, double xmin, const char* who) {
    if (tail.size() < 2) throw InputError(std::string(who) + ": need at least 2 tail values");
    for (double x : tail)
        if (!(x >= xmin)) throw InputError(std::string(who) + ": tail value below x_min");
}

/// ln of the reduced normaliser Zr(s, t) = (e^{s t} - 1)/s = integral_0^t e^{s y} dy, stable
/// for any sign of s and for s -> 0.
double log_reduced_norm(double s, double t) {
    if (t <= 0.0) return -std::numeric_limits<double>::infinity();
    const double st = s * t;
    if (std::fabs(st) < 1e-10) return std::log(t) + 0.5 * st;
    if (s > 0.0) return st + std::log(-std::expm1(-st)) - std::log(s);
    return std::log(-std::expm1(st)) - std::log(-s);
}

struct TruncatedData {
    double sum_y = 0.0;  ///< sum ln(x_i / x_min)
    double n = 0.0;
    double ln_xmin = 0.0;
    double t = 0.0;  ///< ln(x_max / x_min)
};

double truncated_nll(double alpha, void* p) {
    const auto* d = static_cast<const TruncatedData*>(p);
    return alpha * d->sum_y + d->n * d->ln_xmin + d->n * log_reduced_norm(1.0 - alpha, d->t);
}

struct LogNormalData {
    std::span<const double> tail;
    double ln_xmin = 0.0;
};

double lognormal_nll(const gsl_vector* v, void* p) {
    const auto* d = static_cast<const LogNormalData*>(p);
    const double mu = gsl_vector_get(v, 0);
    const double sigma = std::exp(gsl_vector_get(v, 1));
    LogNormalTailFit f{mu, sigma, 0.0, false};
    double nll = 0.0;
    for (double x : d->tail) nll -= lognormal_tail_log_pdf(x, f, std::exp(d->ln_xmin));
    return std::isfinite(nll) ? nll : std::numeric_limits<double>::max();
}

}  // namespace

ExponentialTailFit fit_exponential_tail(std::span<const double> tail, double xmin) {
    require_tail(tail, xmin, "fit_exponential_tail");
    double s = 0.0;
    for (double x : tail) s += x - xmin;
    ExponentialTailFit f;
    const double n = static_cast<double>(tail.size());
    if (!(s > 0.0)) throw InputError("fit_exponential_tail: all tail values equal x_min");
    f.rate = n / s;
    f.log_likelihood = n * std::log(f.rate) - f.rate * s;
    return f;
}

double exponential_tail_log_pdf(double x, const ExponentialTailFit& f, double xmin) {
    return std::log(f.rate) - f.rate * (x - xmin);
}

double lognormal_tail_log_pdf(double x, const LogNormalTailFit& f, double xmin) {
    const double z = (std::log(x) - f.mu) / f.sigma;
    const double z0 = (std::log(xmin) - f.mu) / f.sigma;
    const double log_surv = std::log(0.5) + gsl_sf_log_erfc(z0 / std::numbers::sqrt2);
    return -std::log(x) - std::log(f.sigma) - 0.5 * std::log(2.0 * std::numbers::pi) - 0.5 * z * z -
           log_surv;
}

LogNormalTailFit fit_lognormal_tail(std::span<const double> tail, double xmin) {
    require_tail(tail, xmin, "fit_lognormal_tail");
    double m = 0.0;
    for (double x : tail) m += std::log(x);
    m /= static_cast<double>(tail.size());
    double v = 0.0;
    for (double x : tail) v += (std::log(x) - m) * (std::log(x) - m);
    v /= static_cast<double>(tail.size());
    const double s0 = std::sqrt(std::max(v, 1e-12));

    LogNormalData data{tail, std::log(xmin)};
    gsl_multimin_function fn{&lognormal_nll, 2, &data};
    gsl_vector* x0 = gsl_vector_alloc(2);
    gsl_vector* step = gsl_vector_alloc(2);
    gsl_vector_set(x0, 0, m);
    gsl_vector_set(x0, 1, std::log(s0));
    gsl_vector_set(step, 0, 0.5 * s0 + 0.1);
    gsl_vector_set(step, 1, 0.5);
    gsl_multimin_fminimizer* mz =
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 2);
    gsl_multimin_fminimizer_set(mz, &fn, x0, step);
    int status = GSL_CONTINUE;
    for (int iter = 0; iter < 2000 && status == GSL_CONTINUE; ++iter) {
        if (gsl_multimin_fminimizer_iterate(mz) != GSL_SUCCESS) break;
        status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(mz), 1e-9);
    }
    LogNormalTailFit f;
    f.mu = gsl_vector_get(mz->x, 0);
    f.sigma = std::exp(gsl_vector_get(mz->x, 1));
    f.log_likelihood = -mz->fval;
    f.converged = status == GSL_SUCCESS;
    gsl_multimin_fminimizer_free(mz);
    gsl_vector_free(step);
    gsl_vector_free(x0);
    return f;
}

double truncated_power_law_log_pdf(double x, double alpha, double xmin, double xmax) {
    const double y = std::log(x / xmin);
    return -alpha * y - std::log(xmin) - log_reduced_norm(1.0 - alpha, std::log(xmax / xmin));
}

TruncatedPowerLawFit fit_truncated_power_law(std::span<const double> tail, double xmin,
                                             double xmax) {
    require_tail(tail, xmin, "fit_truncated_power_law");
    if (!(xmax > xmin)) throw InputError("fit_truncated_power_law: need x_max > x_min");
    for (double x : tail)
        if (x > xmax) throw InputError("fit_truncated_power_law: tail value above x_max");
    TruncatedData d;
    d.n = static_cast<double>(tail.size());
    d.ln_xmin = std::log(xmin);
    d.t = std::log(xmax / xmin);
    for (double x : tail) d.sum_y += std::log(x / xmin);

    // The NLL is convex in alpha (log-partition function): a grid locates the bracket, GSL
    // Brent refines it.
    constexpr double lo = -10.0, hi = 20.0;
    constexpr int n_grid = 301;
    const double h = (hi - lo) / (n_grid - 1);
    int best = 0;
    double best_f = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_grid; ++i) {
        const double f = truncated_nll(lo + h * i, &d);
        if (f < best_f) {
            best_f = f;
            best = i;
        }
    }
    TruncatedPowerLawFit r;
    r.xmin = xmin;
    r.xmax = xmax;
    r.alpha = lo + h * best;
    if (best > 0 && best < n_grid - 1) {
        gsl_function fn{&truncated_nll, &d};
        gsl_min_fminimizer* mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_error_handler_t* old = gsl_set_error_handler_off();
        if (gsl_min_fminimizer_set(mz, &fn, r.alpha, r.alpha - h, r.alpha + h) == GSL_SUCCESS) {
            int status = GSL_CONTINUE;
            for (int iter = 0; iter < 200 && status == GSL_CONTINUE; ++iter) {
                gsl_min_fminimizer_iterate(mz);
                status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(mz),
                                               gsl_min_fminimizer_x_upper(mz), 1e-7, 1e-9);
            }
            r.alpha = gsl_min_fminimizer_x_minimum(mz);
            r.converged = status == GSL_SUCCESS;
        } else {
            r.converged = true;  // grid point already at the numerical minimum
        }
        gsl_set_error_handler(old);
        gsl_min_fminimizer_free(mz);
    }
    r.log_likelihood = -truncated_nll(r.alpha, &d);
    const double e = 1e-4;
    const double curv = (truncated_nll(r.alpha + e, &d) - 2.0 * truncated_nll(r.alpha, &d) +
                         truncated_nll(r.alpha - e, &d)) /
                        (e * e);
    r.alpha_error = curv > 0.0 ? 1.0 / std::sqrt(curv) : std::numeric_limits<double>::quiet_NaN();

    std::vector<double> sorted(tail.begin(), tail.end());
    std::sort(sorted.begin(), sorted.end());
    const double s = 1.0 - r.alpha;
    const double lz = log_reduced_norm(s, d.t);
    const double inv_m = 1.0 / static_cast<double>(sorted.size());
    double ks = 0.0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double y = std::log(sorted[i] / xmin);
        const double cdf = y > 0.0 ? std::exp(log_reduced_norm(s, y) - lz) : 0.0;
        ks = std::max(ks, std::max(std::fabs(cdf - static_cast<double>(i) * inv_m),
                                   std::fabs(static_cast<double>(i + 1) * inv_m - cdf)));
    }
    r.ks_distance = ks;
    return r;
}

GRANPIPE_JSON_FIELDS(ExponentialTailFit, rate, log_likelihood)

GRANPIPE_JSON_FIELDS(LogNormalTailFit, mu, sigma, log_likelihood, converged)

GRANPIPE_JSON_FIELDS(TruncatedPowerLawFit, alpha, alpha_error, xmin, xmax, ks_distance,
                     log_likelihood, converged)

}  // namespace granpipe::analysis
