// Welch-averaged periodogram of a real time series and the fit of a 1/f^alpha background.
// References: P. D. Welch, IEEE Trans. Audio Electroacoust. 15, 70 (1967); the 4/3 law of
// Moriyama et al., PRL 80, 2833 (1998) and Peng & Herrmann (PRE 1994).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "analysis/linear_fit.hpp"

namespace granpipe::analysis {

struct WelchParams {
    /// Segment length in samples. 0 (default): the largest power of two <= n/4, which with
    /// 50 % overlap gives at least 7 segments.
    std::size_t segment_length = 0;
};

struct Psd {
    std::vector<double> frequency_hz;  ///< f_k = k / (segment_length dt), k = 0..segment_length/2
    std::vector<double> power;         ///< one-sided PSD in (units of x)^2 / Hz
    double df_hz = 0.0;                ///< frequency spacing
    std::size_t segment_length = 0;
    std::size_t n_segments = 0;
};

/// Welch periodogram: Hann window (periodic), 50 % overlap, mean removed per segment,
/// one-sided, normalised so that sum_k P_k df equals the (windowed) variance of x.
/// dt_s: sample interval in s. Throws granpipe::InputError if x is shorter than a segment
/// or the segment length is < 8.
Psd welch_psd(std::span<const double> x, double dt_s, const WelchParams& params = {});

struct SlopeRangeParams {
    std::size_t skip_low_bins =
        3;  ///< nonzero-frequency bins dropped at the low end (window leakage, trend)
    double flat_slope = 0.3;        ///< local |slope| below this marks the high-frequency floor
    double bins_per_decade = 10.0;  ///< log-binning for the local slopes and the fit
    /// Once a floor is found, f_hi is the top of the highest log-bin whose mean power
    /// exceeds floor_factor times the floor level (so the bend into the floor is excluded).
    double floor_factor = 10.0;
    std::size_t window_bins = 5;  ///< log-bins per local-slope window (half a decade)
};

struct SpectralSlope {
    double alpha = 0.0;        ///< P ~ f^(-alpha); alpha = -slope of log10 P vs log10 f
    double alpha_error = 0.0;  ///< OLS standard error of the slope (see docs: optimistic)
    double f_lo_hz = 0.0;
    double f_hi_hz = 0.0;
    double decades = 0.0;           ///< log10(f_hi / f_lo)
    bool range_ok = false;          ///< at least one decade, >= 10 ordinates and >= 5 log-bins
    std::size_t n_frequencies = 0;  ///< raw periodogram ordinates in the range
    std::string range_method;       ///< "given" or "automatic"
    LinearFit fit;                  ///< on log10 f, log10 P
};

/// Least-squares fit of log10 P vs log10 f over the ordinates with f_lo <= f <= f_hi,
/// after averaging P in logarithmic bins (bins_per_decade per decade; mean log10 f and
/// log10 of the mean P per bin), so that every decade weighs the same: a fit to the raw
/// ordinates is dominated by the highest decade, which holds 90 % of them.
SpectralSlope fit_spectral_slope(const Psd& psd, double f_lo_hz, double f_hi_hz,
                                 double bins_per_decade = 10.0);

/// Automatic range: f_lo = the (skip_low_bins + 1)-th nonzero frequency; f_hi = the top of
/// the highest half-decade window (of the log-binned spectrum) whose local slope is steeper
/// than -flat_slope, scanning down from the Nyquist frequency, so the flat high-frequency
/// floor (noise, aliasing, discreteness of grain counts) is excluded; if such a floor was
/// found, f_hi is lowered further to where the spectrum is floor_factor above the floor. Peaks are
/// not excluded automatically: pass an explicit range if the spectrum has one.
SpectralSlope fit_spectral_slope_auto(const Psd& psd, const SlopeRangeParams& params = {});

/// Local slope of the log-binned spectrum (bins_per_decade per decade over [f_lo, f_hi]):
/// the OLS slope over each run of window_bins consecutive log-bins, sliding by one bin.
struct LocalSlopes {
    std::vector<double> frequency_hz;      ///< geometric centre of each window
    std::vector<double> alpha;             ///< -slope of log10 P against log10 f in the window
    std::vector<double> f_lo_hz, f_hi_hz;  ///< the window's first and last bin (mean f)
};

LocalSlopes local_slopes(const Psd& psd, double f_lo_hz, double f_hi_hz,
                         double bins_per_decade = 10.0, std::size_t window_bins = 5);

struct StraightRangeParams {
    double f_top_hz = 0.0;          ///< upper end of the fit (required, > 0)
    std::size_t skip_low_bins = 3;  ///< nonzero-frequency bins never used at the low end
    double bins_per_decade = 10.0;
    std::size_t window_bins = 5;  ///< log-bins per local-slope window (half a decade)
    /// The range grows down while the next window's local alpha is within this of the
    /// alpha fitted over the range so far.
    double tolerance = 0.15;
};

/// A fit only where the spectrum is straight: starting from the top window_bins log-bins
/// below f_top, the range grows one log-bin at a time towards low frequencies while the
/// local slope of the window that the new bin opens stays within `tolerance` of the fit
/// over the range so far, and stops at the first bend (or at the lowest usable bin).
/// range_method = "straight"; range_ok as for fit_spectral_slope (>= 1 decade).
SpectralSlope fit_spectral_slope_straight(const Psd& psd, const StraightRangeParams& params);

/// The fitted alpha against the 4/3 law (Moriyama et al. 1998; Peng & Herrmann 1994), made
/// only if the fit spans the decade a slope needs (range_ok): z = (alpha - 4/3) / error.
struct FourThirdsTest {
    bool tested = false;
    double z = 0.0;
    bool consistent_2sigma = false;
    std::string reason;  ///< why not tested
};

FourThirdsTest compare_with_four_thirds(const SpectralSlope& s);

void to_json(nlohmann::json& j, const FourThirdsTest& t);
void from_json(const nlohmann::json& j, FourThirdsTest& t);
void to_json(nlohmann::json& j, const LocalSlopes& s);
void from_json(const nlohmann::json& j, LocalSlopes& s);
void to_json(nlohmann::json& j, const Psd& p);
void from_json(const nlohmann::json& j, Psd& p);
void to_json(nlohmann::json& j, const SpectralSlope& s);
void from_json(const nlohmann::json& j, SpectralSlope& s);

}  // namespace granpipe::analysis
