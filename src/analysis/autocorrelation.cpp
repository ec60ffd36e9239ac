// Autocorrelation time and blocking errors; see autocorrelation.hpp.
#include "analysis/autocorrelation.hpp"

#include <cmath>
#include <complex>

#include "analysis/fft.hpp"
#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

std::vector<double> autocorrelation(std::span<const double> x) {
    const std::size_t n = x.size();
    if (n < 2) throw InputError("autocorrelation: need at least 2 values");
    std::size_t len = 1;
    while (len < 2 * n) len *= 2;
    const double m = mean(x);
    std::vector<double> padded(len, 0.0);
    for (std::size_t i = 0; i < n; ++i) padded[i] = x[i] - m;
    auto spec = real_fft(padded);
    for (auto& c : spec) c = std::norm(c);
    const auto acov = inverse_real_fft(spec, len);
    std::vector<double> rho(n);
    for (std::size_t t = 0; t < n; ++t)
        rho[t] = acov[0] > 0.0 ? acov[t] / acov[0] : (t == 0 ? 1.0 : 0.0);
    return rho;
}

double integrated_autocorrelation_time(std::span<const double> x, double window_c) {
    const auto rho = autocorrelation(x);
    double tau = 0.5;
    for (std::size_t w = 1; w < rho.size(); ++w) {
        tau += rho[w];
        if (static_cast<double>(w) >= window_c * tau) break;
    }
    return std::max(tau, 0.5);
}

double blocking_standard_error(std::span<const double> x) {
    std::vector<double> b(x.begin(), x.end());
    double best = stddev(b) / std::sqrt(static_cast<double>(b.size()));
    while (b.size() >= 32) {
        const double se = stddev(b) / std::sqrt(static_cast<double>(b.size()));
        const double se_err = se / std::sqrt(2.0 * static_cast<double>(b.size() - 1));
        std::vector<double> c(b.size() / 2);
        for (std::size_t i = 0; i < c.size(); ++i) c[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
        const double se_next = stddev(c) / std::sqrt(static_cast<double>(c.size()));
        best = std::max(best, se);
        if (se_next <= se + se_err) {  // plateau reached
            best = std::max(best, se_next);
            return best;
        }
        b = std::move(c);
    }
    return std::max(best, stddev(b) / std::sqrt(static_cast<double>(b.size())));
}

SeriesStatistics series_statistics(std::span<const double> x) {
    if (x.size() < 2) throw InputError("series_statistics: need at least 2 values");
    SeriesStatistics s;
    s.n = x.size();
    s.mean = mean(x);
    s.stddev = stddev(x);
    s.relative_fluctuation = s.mean != 0.0 ? s.stddev / std::fabs(s.mean) : 0.0;
    s.tau_int_samples = s.stddev > 0.0 ? integrated_autocorrelation_time(x) : 0.5;
    s.standard_error = s.stddev * std::sqrt(2.0 * s.tau_int_samples / static_cast<double>(s.n));
    s.blocking_standard_error = blocking_standard_error(x);
    return s;
}

GRANPIPE_JSON_FIELDS(SeriesStatistics, n, mean, stddev, relative_fluctuation, tau_int_samples,
                     standard_error, blocking_standard_error)

}  // namespace granpipe::analysis
