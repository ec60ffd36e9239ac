// Pattern velocity from the space-time cross-correlation of density profiles; see
// pattern_velocity.hpp.
#include "analysis/pattern_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "analysis/fft.hpp"
#include "analysis/json_record.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

using Spectrum = std::vector<std::complex<double>>;

/// A profile with its mean removed, as its spectrum and its energy sum (phi - mean)^2.
struct Centred {
    Spectrum spectrum;
    double energy = 0.0;
};

Centred centre(const std::vector<double>& phi) {
    const double m = mean(phi);
    std::vector<double> a(phi.size());
    Centred c;
    for (std::size_t b = 0; b < phi.size(); ++b) {
        a[b] = phi[b] - m;
        c.energy += a[b] * a[b];
    }
    const auto [lo, hi] = std::minmax_element(phi.begin(), phi.end());
    if (*lo == *hi) c.energy = 0.0;  // flat: only round-off is left of phi - mean
    c.spectrum = real_fft(a);
    return c;
}

/// Normalised periodic cross-correlation r(m) = sum_b a_b c_{b+m} / sqrt(E_a E_c), from the
/// spectra: sum_b a_b c_{b+m} is the inverse transform of conj(A) C.
Spectrum cross_spectrum(const Centred& a, const Centred& c) {
    Spectrum x(a.spectrum.size());
    const double norm = 1.0 / std::sqrt(a.energy * c.energy);
    for (std::size_t k = 0; k < x.size(); ++k)
        x[k] = std::conj(a.spectrum[k]) * c.spectrum[k] * norm;
    return x;
}

struct Peak {
    double shift_bins = 0.0;  ///< unwrapped shift of the peak, in bins
    double height = -std::numeric_limits<double>::infinity();
    bool interior = false;  ///< a maximum inside the window, not at its edge
};

/// The highest point of r within [expected - window, expected + window] (periodic index),
/// optionally refined between bins by a parabola through it and its two neighbours.
Peak find_peak(const std::vector<double>& r, double expected_bins, long window, bool sub_bin) {
    const long nb = static_cast<long>(r.size());
    auto at = [&](long m) { return r[static_cast<std::size_t>(((m % nb) + nb) % nb)]; };
    const long centre_bin = std::lround(expected_bins);
    Peak p;
    long best = centre_bin;
    for (long m = centre_bin - window; m <= centre_bin + window; ++m) {
        if (at(m) > p.height) {
            p.height = at(m);
            best = m;
        }
    }
    p.interior = at(best - 1) < p.height && at(best + 1) < p.height;
    p.shift_bins = static_cast<double>(best);
    if (sub_bin && p.interior) {
        const double lo = at(best - 1), hi = at(best + 1);
        const double curvature = lo - 2.0 * p.height + hi;  // < 0 at a strict maximum
        if (curvature < 0.0) p.shift_bins += 0.5 * (lo - hi) / curvature;
    }
    return p;
}

/// Sample pairs (s, s + lag) whose profiles both vary (a flat profile has no pattern).
std::vector<std::size_t> pair_starts(const std::vector<Centred>& c, std::size_t lag) {
    std::vector<std::size_t> s;
    for (std::size_t i = 0; i + lag < c.size(); ++i)
        if (c[i].energy > 0.0 && c[i + lag].energy > 0.0) s.push_back(i);
    return s;
}

/// The lags of the ridge: ridge_points values spread evenly over 1..lag (distinct).
std::vector<std::size_t> ridge_lags(std::size_t lag, std::size_t points) {
    std::vector<std::size_t> lags;
    const std::size_t k = std::max<std::size_t>(points, 1);
    for (std::size_t i = 1; i <= k; ++i) {
        const std::size_t l = std::max<std::size_t>(1, (i * lag + k / 2) / k);
        if (lags.empty() || l > lags.back()) lags.push_back(l);
    }
    if (lags.back() != lag) lags.push_back(lag);
    return lags;
}

}  // namespace

PatternVelocity pattern_velocity(const DensitySeries& f, const PatternVelocityParams& params) {
    const std::size_t n = f.n_samples(), nb = f.n_bins();
    if (n < 2 || nb < 3 || f.time_s.size() != n)
        throw InputError("pattern_velocity: need at least 2 timed density profiles of >= 3 bins");
    if (!(f.bin_width_m > 0.0)) throw InputError("pattern_velocity: bin width must be > 0");
    const double sample_dt = (f.time_s.back() - f.time_s.front()) / static_cast<double>(n - 1);
    if (!(sample_dt > 0.0)) throw InputError("pattern_velocity: sample times must increase");
    std::vector<Centred> c;
    c.reserve(n);
    for (const auto& phi : f.phi) c.push_back(centre(phi));

    PatternVelocity out;
    out.bin_width_m = f.bin_width_m;
    const auto wanted =
        static_cast<std::size_t>(std::max(1.0, std::round(params.lag_s / sample_dt)));
    out.lag_samples = std::min(wanted, std::max<std::size_t>(1, (n - 1) / 2));
    const long window =
        std::max(1L, std::lround(params.max_shift_fraction * static_cast<double>(nb)));

    // The ridge is followed from the first lag outwards: at each lag the peak is sought
    // between no shift and twice the shift the last lag's peak extrapolates to (at least
    // +-3 bins), so that a pattern that has changed shape is not matched to the next band
    // along a nearly regular train; the first lag searches +-L/4.
    std::size_t last_lag = 0;
    double last_shift = 0.0;  // bins
    for (std::size_t lag : ridge_lags(out.lag_samples, params.ridge_points)) {
        const auto starts = pair_starts(c, lag);
        if (starts.empty()) continue;
        Spectrum mean_x(c.front().spectrum.size(), 0.0);
        double dt = 0.0;
        for (std::size_t s : starts) {
            const Spectrum x = cross_spectrum(c[s], c[s + lag]);
            for (std::size_t k = 0; k < x.size(); ++k) mean_x[k] += x[k];
            dt += f.time_s[s + lag] - f.time_s[s];
        }
        for (auto& v : mean_x) v /= static_cast<double>(starts.size());
        dt /= static_cast<double>(starts.size());
        const double expected =
            last_lag == 0 ? 0.0
                          : last_shift * static_cast<double>(lag) / static_cast<double>(last_lag);
        const long half = last_lag == 0
                              ? window
                              : std::min(window, std::max(3L, std::lround(std::fabs(expected))));
        const Peak p = find_peak(inverse_real_fft(mean_x, nb), expected, half, params.sub_bin);
        last_lag = lag;
        last_shift = p.shift_bins;
        out.ridge_lag_s.push_back(dt);
        out.ridge_displacement_m.push_back(p.shift_bins * f.bin_width_m);
        out.ridge_velocity_m_s.push_back(p.shift_bins * f.bin_width_m / dt);
        out.ridge_peak_correlation.push_back(p.height);
    }
    if (out.ridge_lag_s.empty())
        throw InputError("pattern_velocity: no two density profiles with a pattern to compare");

    // Each pair at the lag is searched within half the ridge's shift of it (at least +-3
    // bins): a pair's own best match elsewhere is another band, not this one moved.
    const double ridge_shift = out.ridge_displacement_m.back() / f.bin_width_m;
    const long pair_half =
        std::min(window, std::max(3L, std::lround(0.5 * std::fabs(ridge_shift))));
    double total_dt = 0.0;
    for (std::size_t s : pair_starts(c, out.lag_samples)) {
        const double dt = f.time_s[s + out.lag_samples] - f.time_s[s];
        if (!(dt > 0.0)) continue;
        const auto r = inverse_real_fft(cross_spectrum(c[s], c[s + out.lag_samples]), nb);
        const Peak p = find_peak(r, ridge_shift, pair_half, params.sub_bin);
        if (!p.interior) continue;  // the best match at the window's edge is no match
        out.pair_velocity_m_s.push_back(p.shift_bins * f.bin_width_m / dt);
        total_dt += dt;
    }
    if (!out.pair_velocity_m_s.empty())
        out.lag_s = total_dt / static_cast<double>(out.pair_velocity_m_s.size());
    return out;
}

PatternVelocitySummary summarise(const PatternVelocity& v) {
    PatternVelocitySummary s;
    static_cast<SampleSummary&>(s) = summarise_estimates(v.pair_velocity_m_s);
    s.lag_samples = v.lag_samples;
    s.lag_s = v.lag_s;
    s.ridge = {v.ridge_lag_s, v.ridge_displacement_m, v.ridge_velocity_m_s,
               v.ridge_peak_correlation};
    s.bin_width_m = v.bin_width_m;
    return s;
}

GRANPIPE_JSON_FIELDS(PatternRidge, lag_s, displacement_m, velocity_m_s, peak_correlation)

namespace {

template <typename J, typename S, typename Field>
void pattern_fields(J& j, S& s, Field field) {
    field(j, "lag_samples", s.lag_samples);
    field(j, "lag_s", s.lag_s);
    field(j, "ridge", s.ridge);
    field(j, "bin_width_m", s.bin_width_m);
}

}  // namespace

void to_json(nlohmann::json& j, const PatternVelocitySummary& s) {
    to_json(j, static_cast<const SampleSummary&>(s));
    pattern_fields(j, s, json_record::Put{});
    j["method"] =
        "for every pair of density profiles lag_s apart, the shift of the peak of their "
        "normalised cross-correlation (located between bins by a parabola) over the time "
        "between them; the ridge gives the same for the pairs' mean correlation at shorter "
        "lags";
}

void from_json(const nlohmann::json& j, PatternVelocitySummary& s) {
    from_json(j, static_cast<SampleSummary&>(s));
    pattern_fields(j, s, json_record::Get{});
}

void to_json(nlohmann::json& j, const PatternVelocity& v) {
    j = summarise(v);
}

}  // namespace granpipe::analysis
