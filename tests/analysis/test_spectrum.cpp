// Welch periodogram, spectral slope and spatial-peak test on synthetic signals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/fft.hpp"
#include "analysis/spatial_spectrum.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

namespace {

std::vector<double> white(std::size_t n, std::uint64_t seed) {
    granpipe::Random rng(seed);
    std::vector<double> x(n);
    for (double& v : x) v = rng.normal();
    return x;
}

/// 1/f^alpha noise: white noise shaped by f^(-alpha/2) in Fourier space (FFTW).
std::vector<double> coloured(std::size_t n, double alpha, std::uint64_t seed) {
    auto spec = ga::real_fft(white(n, seed));
    spec[0] = 0.0;
    for (std::size_t k = 1; k < spec.size(); ++k)
        spec[k] *= std::pow(static_cast<double>(k), -0.5 * alpha);
    return ga::inverse_real_fft(spec, n);
}

/// A series whose spectrum is shaped like the pipe's: flat below f_c = 0.3 Hz, f^(-4/3)
/// above it, a bump at 60 Hz (the grain passage) and f^(-2) beyond 100 Hz. dt = 1 ms.
std::vector<double> pipe_like(std::size_t n, std::uint64_t seed) {
    constexpr double dt = 1e-3;
    auto spec = ga::real_fft(white(n, seed));
    spec[0] = 0.0;
    auto shape = [](double f) {
        const double base = std::pow(1.0 + (f / 0.3) * (f / 0.3), -2.0 / 3.0) *
                            std::pow(1.0 + (f / 100.0) * (f / 100.0), -1.0 / 3.0);
        const double at_bump = std::pow(60.0 / 0.3, -4.0 / 3.0);
        return base + 3.0 * at_bump * std::exp(-0.5 * std::pow((f - 60.0) / 12.0, 2.0));
    };
    for (std::size_t k = 1; k < spec.size(); ++k)
        spec[k] *= std::sqrt(shape(static_cast<double>(k) / (static_cast<double>(n) * dt)));
    return ga::inverse_real_fft(spec, n);
}

}  // namespace

TEST(Welch, WhiteNoiseIsFlatAndNormalisedToVariance) {
    const auto x = white(1 << 15, 21);
    const double dt = 0.01;
    const auto p = ga::welch_psd(x, dt, {1024});
    EXPECT_EQ(p.segment_length, 1024u);
    EXPECT_EQ(p.n_segments, 63u);
    EXPECT_NEAR(p.frequency_hz.back(), 0.5 / dt, 1e-12);
    double total = 0.0;
    for (double v : p.power) total += v * p.df_hz;
    EXPECT_NEAR(total, ga::variance(x), 0.03 * ga::variance(x));
    // One-sided white-noise level 2 sigma^2 dt.
    EXPECT_NEAR(p.power[100], 2.0 * dt, 0.3 * 2.0 * dt);
    const auto s = ga::fit_spectral_slope(p, 1.0, 40.0);
    EXPECT_NEAR(s.alpha, 0.0, 0.05);
}

TEST(Welch, FourThirdsNoiseSlopeRecoveredWithAutomaticRange) {
    const auto x = coloured(1 << 16, 4.0 / 3.0, 22);
    const auto p = ga::welch_psd(x, 1e-3);
    const auto s = ga::fit_spectral_slope_auto(p);
    EXPECT_NEAR(s.alpha, 4.0 / 3.0, 0.1);
    EXPECT_TRUE(s.range_ok);
    EXPECT_GE(s.decades, 1.0);
    EXPECT_LT(s.alpha_error, 0.05);
    EXPECT_EQ(s.range_method, "automatic");
}

TEST(Welch, AutomaticRangeStopsAtHighFrequencyFloor) {
    // Steep f^-2 spectrum plus a white floor: the automatic range must exclude the floor.
    auto x = coloured(1 << 16, 2.0, 23);
    const double rms = std::sqrt(ga::variance(x));
    const auto w = white(x.size(), 24);
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] += 0.05 * rms * w[i];  // floor crosses the f^-2 law near 0.055 Hz
    const auto p = ga::welch_psd(x, 1.0);
    const auto s = ga::fit_spectral_slope_auto(p);
    EXPECT_LT(s.f_hi_hz, 0.2);  // Nyquist 0.5 Hz; the floor dominates above ~0.06 Hz
    EXPECT_TRUE(s.range_ok);
    EXPECT_NEAR(s.alpha, 2.0, 0.15) << "f_hi " << s.f_hi_hz << " f_lo " << s.f_lo_hz;
}

TEST(Welch, StraightRangeBelowTheBumpRecoversFourThirds) {
    const auto p = ga::welch_psd(pipe_like(1 << 20, 25), 1e-3, {1 << 15});
    // Local slopes: about 4/3 from 2 to 20 Hz, falling to ~0 and below across the bump.
    const ga::LocalSlopes ls = ga::local_slopes(p, 0.1, 400.0);
    ASSERT_GT(ls.alpha.size(), 20u);
    double min_bump = 10.0;
    for (std::size_t i = 0; i < ls.alpha.size(); ++i) {
        if (ls.frequency_hz[i] > 3.0 && ls.frequency_hz[i] < 15.0) {
            EXPECT_NEAR(ls.alpha[i], 4.0 / 3.0, 0.15) << ls.frequency_hz[i];
        }
        if (ls.frequency_hz[i] > 40.0 && ls.frequency_hz[i] < 70.0)
            min_bump = std::min(min_bump, ls.alpha[i]);
    }
    EXPECT_LT(min_bump, 0.5);
    // The straight fit below f_top = 24 Hz: one decade or more, 4/3, not into the bend.
    ga::StraightRangeParams sp;
    sp.f_top_hz = 24.0;
    const ga::SpectralSlope s = ga::fit_spectral_slope_straight(p, sp);
    std::printf("straight range %.3g-%.3g Hz: alpha %.3f +- %.3f\n", s.f_lo_hz, s.f_hi_hz, s.alpha,
                s.alpha_error);
    EXPECT_EQ(s.range_method, "straight");
    EXPECT_TRUE(s.range_ok);
    EXPECT_LE(s.f_hi_hz, 24.0);
    EXPECT_GT(s.f_lo_hz, 0.5);  // the spectrum bends below ~1 Hz
    EXPECT_LT(s.f_lo_hz, 2.4);
    EXPECT_NEAR(s.alpha, 4.0 / 3.0, 0.06);
    // The automatic range runs one straight line through the bump and beyond.
    const ga::SpectralSlope whole = ga::fit_spectral_slope_auto(p);
    EXPECT_GT(whole.f_hi_hz, 100.0);
    // Too short a record for any window below f_top: an input error.
    sp.f_top_hz = 0.05;
    EXPECT_THROW(ga::fit_spectral_slope_straight(p, sp), granpipe::InputError);
}

TEST(Welch, TooShortSeriesThrows) {
    const std::vector<double> x(10, 1.0);
    EXPECT_THROW(ga::welch_psd(x, 1.0), granpipe::InputError);
}

TEST(SpatialSpectrum, SinusoidIsDominantWhiteNoiseIsNot) {
    const std::size_t nb = 256, ns = 50;
    const double w = 0.01;
    granpipe::Random rng(25);
    std::vector<std::vector<double>> sine(ns, std::vector<double>(nb)),
        noise(ns, std::vector<double>(nb));
    for (std::size_t k = 0; k < ns; ++k) {
        const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
        for (std::size_t b = 0; b < nb; ++b) {
            sine[k][b] =
                0.5 +
                0.1 * std::sin(2.0 * std::numbers::pi * 8.0 * static_cast<double>(b) / nb + phase) +
                0.1 * rng.normal();
            noise[k][b] = 0.5 + 0.1 * rng.normal();
        }
    }
    const auto s = ga::spatial_power_spectrum(sine, w);
    EXPECT_TRUE(s.dominant);
    EXPECT_EQ(s.peak_mode, 8u);
    EXPECT_NEAR(s.peak_wavelength_m, nb * w / 8.0, 1e-12);
    EXPECT_GT(s.prominence, 10.0);
    const auto n = ga::spatial_power_spectrum(noise, w);
    EXPECT_FALSE(n.dominant);
    EXPECT_GT(n.p_global, 0.01);
    // Normalisation: sum P dq = mean variance (population) of the profiles.
    double total = 0.0;
    for (double v : n.power) total += v / n.pipe_length_m;
    double var = 0.0;
    for (const auto& prof : noise) var += ga::variance(prof) * (nb - 1.0) / nb;
    EXPECT_NEAR(total, var / ns, 1e-9);
}
