// Velocity-profile flatness; see velocity_profile.hpp.
#include "analysis/velocity_profile.hpp"

#include <gsl/gsl_multifit.h>

#include <algorithm>
#include <cmath>

#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

VelocityProfile velocity_profile(std::span<const double> y_m, std::span<const double> vx_m_s,
                                 const VelocityProfileParams& params) {
    if (y_m.size() != vx_m_s.size())
        throw InputError("velocity_profile: y and vx differ in length");
    if (!(params.y_max_m > params.y_min_m) || params.n_bins < 3)
        throw InputError("velocity_profile: need y_max > y_min and at least 3 bins");
    const std::size_t nb = params.n_bins;
    const double width = params.y_max_m - params.y_min_m;
    std::vector<double> s1(nb, 0.0), s2(nb, 0.0);
    std::vector<std::size_t> cnt(nb, 0);
    for (std::size_t i = 0; i < y_m.size(); ++i) {
        const double u = (y_m[i] - params.y_min_m) / width;
        if (u < 0.0 || u > 1.0) continue;
        const std::size_t b =
            std::min(nb - 1, static_cast<std::size_t>(u * static_cast<double>(nb)));
        s1[b] += vx_m_s[i];
        s2[b] += vx_m_s[i] * vx_m_s[i];
        ++cnt[b];
    }
    VelocityProfile p;
    std::vector<double> sx, vy, wt;
    for (std::size_t b = 0; b < nb; ++b) {
        const double yc =
            params.y_min_m + (static_cast<double>(b) + 0.5) * width / static_cast<double>(nb);
        if (cnt[b] == 0) continue;
        const double n = static_cast<double>(cnt[b]);
        const double m = s1[b] / n;
        const double var = cnt[b] > 1 ? std::max(0.0, (s2[b] - n * m * m) / (n - 1.0)) : 0.0;
        p.y_centre_m.push_back(yc);
        p.v_mean_m_s.push_back(m);
        p.v_error_m_s.push_back(std::sqrt(var / n));
        p.count.push_back(cnt[b]);
        sx.push_back((yc - 0.5 * (params.y_min_m + params.y_max_m)) / (0.5 * width));
        vy.push_back(m);
    }
    const std::size_t k = vy.size();
    if (k < 3) throw InputError("velocity_profile: fewer than 3 populated bins");
    // Weights 1/error^2; bins without an error estimate get the median weight.
    std::vector<double> pos;
    for (double e : p.v_error_m_s)
        if (e > 0.0) pos.push_back(1.0 / (e * e));
    std::sort(pos.begin(), pos.end());
    const double wdefault = pos.empty() ? 1.0 : pos[pos.size() / 2];
    for (double e : p.v_error_m_s) wt.push_back(e > 0.0 ? 1.0 / (e * e) : wdefault);

    gsl_matrix* X = gsl_matrix_alloc(k, 3);
    gsl_vector* Y = gsl_vector_alloc(k);
    gsl_vector* W = gsl_vector_alloc(k);
    gsl_vector* C = gsl_vector_alloc(3);
    gsl_matrix* cov = gsl_matrix_alloc(3, 3);
    for (std::size_t i = 0; i < k; ++i) {
        gsl_matrix_set(X, i, 0, 1.0);
        gsl_matrix_set(X, i, 1, sx[i]);
        gsl_matrix_set(X, i, 2, sx[i] * sx[i]);
        gsl_vector_set(Y, i, vy[i]);
        gsl_vector_set(W, i, wt[i]);
    }
    double chisq = 0.0;
    gsl_multifit_linear_workspace* ws = gsl_multifit_linear_alloc(k, 3);
    gsl_multifit_wlinear(X, W, Y, C, cov, &chisq, ws);
    gsl_multifit_linear_free(ws);
    const double dof = static_cast<double>(k) - 3.0;
    p.chi2_parabola = dof > 0.0 ? chisq / dof : 0.0;
    // Conservative errors: inflate by sqrt(chi2/dof) when the scatter exceeds the error bars.
    const double inflate = std::sqrt(std::max(1.0, p.chi2_parabola));
    p.a = gsl_vector_get(C, 0);
    p.b = gsl_vector_get(C, 1);
    p.c = gsl_vector_get(C, 2);
    p.a_error = std::sqrt(gsl_matrix_get(cov, 0, 0)) * inflate;
    p.b_error = std::sqrt(gsl_matrix_get(cov, 1, 1)) * inflate;
    p.c_error = std::sqrt(gsl_matrix_get(cov, 2, 2)) * inflate;
    gsl_matrix_free(cov);
    gsl_vector_free(C);
    gsl_vector_free(W);
    gsl_vector_free(Y);
    gsl_matrix_free(X);

    double sw = 0.0, swv = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
        sw += wt[i];
        swv += wt[i] * vy[i];
    }
    p.constant_m_s = swv / sw;
    double c2 = 0.0;
    for (std::size_t i = 0; i < k; ++i)
        c2 += wt[i] * (vy[i] - p.constant_m_s) * (vy[i] - p.constant_m_s);
    p.chi2_constant = c2 / (static_cast<double>(k) - 1.0);

    const std::size_t lo = std::min(params.wall_bins, (k - 1) / 2);
    const std::size_t hi = k - lo;
    double vmin = vy[lo], vmax = vy[lo], vsum = 0.0;
    for (std::size_t i = lo; i < hi; ++i) {
        vmin = std::min(vmin, vy[i]);
        vmax = std::max(vmax, vy[i]);
        vsum += vy[i];
    }
    const double vmean = vsum / static_cast<double>(hi - lo);
    p.flatness = vmean != 0.0 ? (vmax - vmin) / std::fabs(vmean) : 0.0;
    p.relative_curvature = p.a != 0.0 ? std::fabs(p.c) / std::fabs(p.a) : 0.0;
    p.flat = p.relative_curvature < params.flat_tolerance || std::fabs(p.c) < 2.0 * p.c_error;
    return p;
}

GRANPIPE_JSON_FIELDS(VelocityProfile, y_centre_m, v_mean_m_s, v_error_m_s, count, a, b, c, a_error,
                     b_error, c_error, chi2_parabola, chi2_constant, constant_m_s, flatness,
                     relative_curvature, flat)

}  // namespace granpipe::analysis
