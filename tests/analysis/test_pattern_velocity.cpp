// Pattern velocity on synthetic travelling density patterns of known speed, sampled as the
// run samples them: bins of 2 cm every 0.01 s, so a band moves less than a bin per sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/pattern_velocity.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

namespace {

constexpr double kW = 0.02;       // bin width (m), 2R as in the default run
constexpr std::size_t kNb = 333;  // L = 6.66 m
constexpr double kDt = 0.01;      // 1,000 steps of 1e-5 s
constexpr double kL = kW * kNb;

/// A Gaussian bump of the area fraction: centre (m), width (m), height, velocity (m/s).
struct Band {
    double x_m, width_m, height, v_m_s;
};

std::vector<Band> random_bands(granpipe::Random& rng, double spacing_lo_m, double spacing_hi_m,
                               double width_lo_m, double width_hi_m, double height, double v_m_s) {
    std::vector<Band> bands;
    for (double x = 0.0; x < kL - spacing_hi_m;) {
        bands.push_back(
            {x, rng.uniform(width_lo_m, width_hi_m), rng.uniform(0.5, 1.5) * height, v_m_s});
        x += rng.uniform(spacing_lo_m, spacing_hi_m);
    }
    return bands;
}

/// Adds the bumps, averaged over each bin (as the area fraction is), each over the bins
/// within six widths of its centre.
void add_bands(std::vector<double>& phi, const std::vector<Band>& bands) {
    constexpr int kSub = 10;  // points per bin for the bin average
    const long nb = static_cast<long>(kNb);
    for (const Band& band : bands) {
        const double centre = band.x_m - kL * std::floor(band.x_m / kL);
        const long first = static_cast<long>(std::floor((centre - 6.0 * band.width_m) / kW));
        const long last = static_cast<long>(std::floor((centre + 6.0 * band.width_m) / kW));
        for (long b = first; b <= last; ++b) {
            double sum = 0.0;
            for (int q = 0; q < kSub; ++q) {
                const double d = (static_cast<double>(b) + (q + 0.5) / kSub) * kW - centre;
                sum += band.height * std::exp(-0.5 * d * d / (band.width_m * band.width_m));
            }
            phi[static_cast<std::size_t>(((b % nb) + nb) % nb)] += sum / kSub;
        }
    }
}

/// One sample later: each bump moves on and its height drifts by a random walk of step
/// `height_step`.
void advance(std::vector<Band>& bands, granpipe::Random& rng, double height_step) {
    for (Band& band : bands) {
        band.x_m += band.v_m_s * kDt;
        band.height = std::max(0.0, band.height + height_step * rng.normal());
    }
}

granpipe::DensitySeries empty_field() {
    granpipe::DensitySeries f;
    f.bin_width_m = kW;
    return f;
}

void push(granpipe::DensitySeries& f, std::vector<double> phi, std::size_t s) {
    f.step.push_back(static_cast<std::int64_t>(1000 * s));
    f.time_s.push_back(kDt * static_cast<double>(s));
    f.x_com_m.push_back(0.0);
    f.phi.push_back(std::move(phi));
}

/// Irregular dense bands (0.25-0.9 m apart, 6-20 cm wide) travelling at v_m_s and slowly
/// changing, plus white noise of amplitude `noise`.
granpipe::DensitySeries travelling(double v_m_s, std::size_t samples, double noise,
                                   std::uint64_t seed) {
    granpipe::Random rng(seed);
    auto bands = random_bands(rng, 0.25, 0.9, 0.06, 0.2, 0.1, v_m_s);
    granpipe::DensitySeries f = empty_field();
    for (std::size_t s = 0; s < samples; ++s) {
        std::vector<double> phi(kNb, 0.6);
        add_bands(phi, bands);
        for (double& p : phi) p += noise * rng.normal();
        push(f, std::move(phi), s);
        advance(bands, rng, 0.003);
    }
    return f;
}

}  // namespace

TEST(PatternVelocity, ResolvesASpeedBelowOneBinPerSample) {
    // 1.63 m/s = 0.815 bins per sample: the integer shift of successive profiles is 1 bin,
    // i.e. 2 m/s, for every pair.
    const auto f = travelling(1.63, 200, 0.005, 3);
    const ga::PatternVelocity v = ga::pattern_velocity(f);
    const nlohmann::json j = v;
    std::printf("median %.4f m/s over %zu pairs at lag %zu; ridge at the lag %.4f m/s\n",
                j["median"].get<double>(), v.pair_velocity_m_s.size(), v.lag_samples,
                v.ridge_velocity_m_s.back());
    EXPECT_EQ(v.lag_samples, 20u);  // 0.2 s
    EXPECT_NEAR(v.lag_s, 0.2, 1e-9);
    EXPECT_GT(v.pair_velocity_m_s.size(), 170u);
    EXPECT_NEAR(j["median"].get<double>(), 1.63, 0.02);
    for (double u : v.ridge_velocity_m_s) EXPECT_NEAR(u, 1.63, 0.05);

    // What the integer shift of successive profiles gives: whole bins per sample only.
    ga::PatternVelocityParams integer;
    integer.sub_bin = false;
    integer.lag_s = kDt;
    const nlohmann::json old = ga::pattern_velocity(f, integer);
    EXPECT_NEAR(old["median"].get<double>(), 2.0, 1e-9);
}

TEST(PatternVelocity, SlowBackwardStillAndFastPatterns) {
    for (double v_true : {-0.47, 0.0, 0.31, 3.9}) {
        const auto f = travelling(v_true, 150, 0.005, 7);
        const nlohmann::json j = ga::pattern_velocity(f);
        EXPECT_NEAR(j["median"].get<double>(), v_true, 0.02) << v_true;
        EXPECT_NEAR(j["ridge"]["velocity_m_s"].back().get<double>(), v_true, 0.02) << v_true;
    }
}

TEST(PatternVelocity, NoisyPatternStillWithinAFewPercent) {
    const auto f = travelling(1.2, 300, 0.03, 11);
    const nlohmann::json j = ga::pattern_velocity(f);
    EXPECT_NEAR(j["median"].get<double>(), 1.2, 0.04);
}

TEST(PatternVelocity, BandsAreToldFromTheGrainTexture) {
    // As in the pipe: long bands at 1.9 m/s, slowly changing, under a fine texture of
    // single grains (1-2 cm wide, a few cm apart) moving with the grains at 1.1 m/s, whose
    // heights keep a memory of 0.7 per sample (grains change lanes and bins), so the
    // texture is forgotten within a few samples. Successive profiles see the texture;
    // 0.2 s apart, the bands.
    granpipe::Random rng(5);
    auto bands = random_bands(rng, 0.3, 0.8, 0.08, 0.15, 0.08, 1.9);
    auto grains = random_bands(rng, 0.025, 0.06, 0.008, 0.015, 0.1, 1.1);
    granpipe::DensitySeries f = empty_field();
    for (std::size_t s = 0; s < 250; ++s) {
        std::vector<double> phi(kNb, 0.6);
        add_bands(phi, bands);
        add_bands(phi, grains);
        push(f, std::move(phi), s);
        advance(bands, rng, 0.002);
        advance(grains, rng, 0.0);
        for (Band& g : grains) g.height = 0.7 * g.height + std::sqrt(1 - 0.49) * 0.1 * rng.normal();
    }
    const ga::PatternVelocity v = ga::pattern_velocity(f);
    const nlohmann::json j = v;
    std::printf("ridge: %.3f m/s at %.2f s ... %.3f m/s at %.2f s; median %.3f m/s\n",
                v.ridge_velocity_m_s.front(), v.ridge_lag_s.front(), v.ridge_velocity_m_s.back(),
                v.ridge_lag_s.back(), j["median"].get<double>());
    EXPECT_NEAR(j["median"].get<double>(), 1.9, 0.05);
    EXPECT_LT(v.ridge_velocity_m_s.front(), 1.5);  // one sample apart: mostly the texture
}

TEST(PatternVelocity, RegularTrainIsNotMatchedToTheNextBand) {
    // Seven bands L/7 = 0.95 m apart creep at 0.4 m/s while their heights forget
    // themselves within a few samples (memory 0.8 per sample): 0.2 s apart, the profile
    // matches itself shifted by 0.08 m about as well as shifted by one band spacing more.
    // Following the ridge out from short lags keeps the band on itself.
    granpipe::Random rng(17);
    std::vector<Band> bands;
    for (int k = 0; k < 7; ++k) bands.push_back({k * kL / 7.0, 0.1, 0.1, 0.4});
    granpipe::DensitySeries f = empty_field();
    for (std::size_t s = 0; s < 200; ++s) {
        std::vector<double> phi(kNb, 0.6);
        add_bands(phi, bands);
        for (double& p : phi) p += 0.005 * rng.normal();
        push(f, std::move(phi), s);
        advance(bands, rng, 0.0);
        for (Band& b : bands) b.height = 0.1 + 0.8 * (b.height - 0.1) + 0.6 * 0.05 * rng.normal();
    }
    const nlohmann::json j = ga::pattern_velocity(f);
    EXPECT_NEAR(j["median"].get<double>(), 0.4, 0.05);
    EXPECT_NEAR(j["ridge"]["velocity_m_s"].back().get<double>(), 0.4, 0.05);
}

TEST(PatternVelocity, RefusesTooLittleData) {
    granpipe::DensitySeries f;
    f.bin_width_m = kW;
    f.phi = {std::vector<double>(kNb, 0.6)};
    f.time_s = {0.0};
    EXPECT_THROW(ga::pattern_velocity(f), granpipe::InputError);
    f.phi.push_back(std::vector<double>(kNb, 0.6));  // two flat profiles: no pattern
    f.time_s.push_back(kDt);
    EXPECT_THROW(ga::pattern_velocity(f), granpipe::InputError);
}
