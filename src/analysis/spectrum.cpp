// Welch periodogram and spectral-slope fits; see spectrum.hpp.
#include "analysis/spectrum.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/fft.hpp"
#include "analysis/json_record.hpp"
#include "core/error.hpp"

namespace granpipe::analysis {

Psd welch_psd(std::span<const double> x, double dt_s, const WelchParams& params) {
    if (!(dt_s > 0.0)) throw InputError("welch_psd: sample interval must be > 0");
    std::size_t len = params.segment_length;
    if (len == 0) {
        len = 1;
        while (len * 2 <= x.size() / 4) len *= 2;
    }
    if (len < 8 || x.size() < len)
        throw InputError("welch_psd: series of " + std::to_string(x.size()) +
                         " samples too short for segment length " + std::to_string(len));
    std::vector<double> window(len);
    double wsum2 = 0.0;
    for (std::size_t j = 0; j < len; ++j) {
        window[j] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(j) /
                                          static_cast<double>(len)));
        wsum2 += window[j] * window[j];
    }
    const std::size_t hop = len / 2;
    const std::size_t nk = len / 2 + 1;
    Psd p;
    p.segment_length = len;
    p.df_hz = 1.0 / (static_cast<double>(len) * dt_s);
    p.power.assign(nk, 0.0);
    std::vector<double> seg(len);
    for (std::size_t start = 0; start + len <= x.size(); start += hop) {
        double m = 0.0;
        for (std::size_t j = 0; j < len; ++j) m += x[start + j];
        m /= static_cast<double>(len);
        for (std::size_t j = 0; j < len; ++j) seg[j] = (x[start + j] - m) * window[j];
        const auto spec = real_fft(seg);
        for (std::size_t k = 0; k < nk; ++k) p.power[k] += std::norm(spec[k]);
        ++p.n_segments;
    }
    // One-sided density: factor 2 except at DC and (even length) Nyquist; dividing by
    // fs sum w^2 makes sum P df = sum (w x)^2 / sum w^2 (Parseval).
    const double fs = 1.0 / dt_s;
    const double norm = 1.0 / (fs * wsum2 * static_cast<double>(p.n_segments));
    p.frequency_hz.resize(nk);
    for (std::size_t k = 0; k < nk; ++k) {
        const bool edge = k == 0 || (len % 2 == 0 && k == len / 2);
        p.power[k] *= norm * (edge ? 1.0 : 2.0);
        p.frequency_hz[k] = static_cast<double>(k) * p.df_hz;
    }
    return p;
}

namespace {

/// Mean power in logarithmically spaced frequency bins over [f_lo, f_hi]: x = mean log10 f,
/// y = log10 (mean P), bottom and top = lowest and highest frequency in the bin.
struct LogBinned {
    std::vector<double> x, y, bottom, top;
    std::size_t n_raw = 0;  ///< raw periodogram ordinates used
};

LogBinned log_bin(const Psd& psd, double f_lo, double f_hi, double bins_per_decade) {
    LogBinned r;
    if (!(f_hi > f_lo) || !(f_lo > 0.0)) return r;
    const double decades = std::log10(f_hi / f_lo);
    const auto nbin = static_cast<std::size_t>(std::max(1.0, std::ceil(decades * bins_per_decade)));
    std::vector<double> sp(nbin, 0.0), sf(nbin, 0.0), top(nbin, 0.0),
        bottom(nbin, std::numeric_limits<double>::infinity());
    std::vector<int> c(nbin, 0);
    for (std::size_t k = 1; k < psd.frequency_hz.size(); ++k) {
        const double f = psd.frequency_hz[k];
        if (f < f_lo || f > f_hi || !(psd.power[k] > 0.0)) continue;
        auto b =
            static_cast<std::size_t>(std::log10(f / f_lo) / decades * static_cast<double>(nbin));
        b = std::min(b, nbin - 1);
        sp[b] += psd.power[k];
        sf[b] += std::log10(f);
        top[b] = std::max(top[b], f);
        bottom[b] = std::min(bottom[b], f);
        ++c[b];
        ++r.n_raw;
    }
    for (std::size_t b = 0; b < nbin; ++b)
        if (c[b] > 0) {
            r.x.push_back(sf[b] / c[b]);
            r.y.push_back(std::log10(sp[b] / c[b]));
            r.top.push_back(top[b]);
            r.bottom.push_back(bottom[b]);
        }
    return r;
}

}  // namespace

SpectralSlope fit_spectral_slope(const Psd& psd, double f_lo_hz, double f_hi_hz,
                                 double bins_per_decade) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t k = 1; k < psd.frequency_hz.size(); ++k) {
        const double f = psd.frequency_hz[k];
        if (f >= f_lo_hz && f <= f_hi_hz && psd.power[k] > 0.0) {
            lo = std::min(lo, f);
            hi = std::max(hi, f);
        }
    }
    if (!(hi > lo)) throw InputError("fit_spectral_slope: fewer than 2 frequencies in range");
    const LogBinned b = log_bin(psd, lo, hi, bins_per_decade);
    SpectralSlope s;
    s.range_method = "given";
    s.fit = fit_line(b.x, b.y);
    s.alpha = -s.fit.slope;
    s.alpha_error = s.fit.slope_error;
    s.f_lo_hz = lo;
    s.f_hi_hz = hi;
    s.decades = std::log10(hi / lo);
    s.n_frequencies = b.n_raw;
    s.range_ok = s.decades >= 1.0 - 1e-9 && b.n_raw >= 10 && b.x.size() >= 5;
    return s;
}

SpectralSlope fit_spectral_slope_auto(const Psd& psd, const SlopeRangeParams& params) {
    const std::size_t nk = psd.frequency_hz.size();
    if (nk < params.skip_low_bins + 4)
        throw InputError("fit_spectral_slope_auto: spectrum too short");
    const double f_lo = psd.frequency_hz[1 + params.skip_low_bins];
    const double f_top = psd.frequency_hz[nk - 1];
    const LogBinned b = log_bin(psd, f_lo, f_top, params.bins_per_decade);
    double f_hi = f_top;
    const std::size_t w = std::max<std::size_t>(params.window_bins, 3);
    if (b.x.size() >= w) {
        // Scan down from the top: the first window steeper than -flat_slope ends the floor.
        std::size_t end = b.x.size();
        for (; end >= w; --end) {
            const LinearFit lf =
                fit_line(std::span(b.x).subspan(end - w, w), std::span(b.y).subspan(end - w, w));
            if (lf.slope < -params.flat_slope) break;
        }
        if (end < w) end = w;
        if (end < b.x.size()) {
            // A floor was found: its level is the mean log-power above the steep window;
            // stop where the spectrum is floor_factor above it, so the bend is excluded too.
            double floor = 0.0;
            for (std::size_t i = end; i < b.x.size(); ++i) floor += b.y[i];
            floor /= static_cast<double>(b.x.size() - end);
            std::size_t last = end;
            while (last > 1 && b.y[last - 1] < floor + std::log10(params.floor_factor)) --last;
            f_hi = b.top[last - 1];
        }
    }
    SpectralSlope s = fit_spectral_slope(psd, f_lo, f_hi, params.bins_per_decade);
    s.range_method = "automatic";
    return s;
}

LocalSlopes local_slopes(const Psd& psd, double f_lo_hz, double f_hi_hz, double bins_per_decade,
                         std::size_t window_bins) {
    const LogBinned b = log_bin(psd, f_lo_hz, f_hi_hz, bins_per_decade);
    const std::size_t w = std::max<std::size_t>(window_bins, 3);
    LocalSlopes out;
    for (std::size_t i = 0; i + w <= b.x.size(); ++i) {
        const LinearFit lf = fit_line(std::span(b.x).subspan(i, w), std::span(b.y).subspan(i, w));
        out.frequency_hz.push_back(std::pow(10.0, 0.5 * (b.x[i] + b.x[i + w - 1])));
        out.alpha.push_back(-lf.slope);
        out.f_lo_hz.push_back(std::pow(10.0, b.x[i]));
        out.f_hi_hz.push_back(std::pow(10.0, b.x[i + w - 1]));
    }
    return out;
}

SpectralSlope fit_spectral_slope_straight(const Psd& psd, const StraightRangeParams& params) {
    const std::size_t nk = psd.frequency_hz.size();
    if (nk < params.skip_low_bins + 4)
        throw InputError("fit_spectral_slope_straight: spectrum too short");
    if (!(params.f_top_hz > 0.0))
        throw InputError("fit_spectral_slope_straight: the top of the range must be > 0 Hz");
    const double f_lo = psd.frequency_hz[1 + params.skip_low_bins];
    const double f_top = std::min(params.f_top_hz, psd.frequency_hz[nk - 1]);
    if (!(f_lo < f_top))
        throw InputError(
            fmt::format("the lowest usable frequency {:.3g} Hz lies above the top "
                        "of the fit range {:.3g} Hz: run longer",
                        f_lo, f_top));
    const LogBinned b = log_bin(psd, f_lo, f_top, params.bins_per_decade);
    const std::size_t w = std::max<std::size_t>(params.window_bins, 3);
    if (b.x.size() < w)
        throw InputError(
            fmt::format("only {} log-bins from {:.3g} to {:.3g} Hz (a window needs "
                        "{}): run longer",
                        b.x.size(), f_lo, f_top, w));
    std::size_t first = b.x.size() - w;  // the range is log-bins [first, end)
    while (first > 0) {
        const std::size_t n = b.x.size() - first;
        const double alpha =
            -fit_line(std::span(b.x).subspan(first, n), std::span(b.y).subspan(first, n)).slope;
        const double local =
            -fit_line(std::span(b.x).subspan(first - 1, w), std::span(b.y).subspan(first - 1, w))
                 .slope;
        if (std::fabs(local - alpha) > params.tolerance) break;
        --first;
    }
    SpectralSlope s =
        fit_spectral_slope(psd, b.bottom[first], b.top.back(), params.bins_per_decade);
    s.range_method = "straight";
    return s;
}

FourThirdsTest compare_with_four_thirds(const SpectralSlope& s) {
    FourThirdsTest t;
    if (!s.range_ok) {
        t.reason = fmt::format("the fit range {:.3g}-{:.3g} Hz spans {:.2f} decades, less than one",
                               s.f_lo_hz, s.f_hi_hz, s.decades);
        return t;
    }
    t.tested = true;
    t.z = s.alpha_error > 0.0 ? (s.alpha - 4.0 / 3.0) / s.alpha_error : 0.0;
    t.consistent_2sigma = std::fabs(t.z) < 2.0;
    return t;
}

void to_json(nlohmann::json& j, const FourThirdsTest& t) {
    j = nlohmann::json{{"tested", t.tested}, {"alpha_reference", 4.0 / 3.0}};
    if (t.tested) {
        j["z"] = t.z;
        j["consistent_2sigma"] = t.consistent_2sigma;
        j["note"] = "alpha_error is the OLS error of the log-binned fit (optimistic)";
    } else {
        j["reason"] = t.reason;
    }
}

void from_json(const nlohmann::json& j, FourThirdsTest& t) {
    t = FourThirdsTest{};
    json_record::get(j, "tested", t.tested);
    if (t.tested) {
        json_record::get(j, "z", t.z);
        json_record::get(j, "consistent_2sigma", t.consistent_2sigma);
    } else {
        json_record::get(j, "reason", t.reason);
    }
}

GRANPIPE_JSON_FIELDS(LocalSlopes, frequency_hz, alpha, f_lo_hz, f_hi_hz)

GRANPIPE_JSON_FIELDS(Psd, frequency_hz, power, df_hz, segment_length, n_segments)

GRANPIPE_JSON_FIELDS(SpectralSlope, alpha, alpha_error, f_lo_hz, f_hi_hz, decades, range_ok,
                     n_frequencies, range_method, fit)

}  // namespace granpipe::analysis
