// The data the analysis figures are drawn from: the velocity profile's parabola is the
// one the fit made, over the free width it was made on, against the distance from the
// wall's inner surface; a bootstrap p of 0 reads p < 1/B; the spatial spectrum's axis is
// in cycles per metre; the moving space-time frame follows the dense bands when the
// analysis measured their speed.
#include "run/analysis_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "run/figures.hpp"

namespace granpipe {
namespace {

namespace ga = granpipe::analysis;

// The default run: R = 1 cm, D = 5 cm between the wall centre lines, wall grains R/3,
// so the free width is 5 cm - 2 R/3 and the lower inner surface is at y = R/3.
AnalysedRun run_section() {
    AnalysedRun run;
    run.grain_radius_m = 0.01;
    run.pipe_width_m = 0.05;
    run.free_width_m = 0.05 - 0.02 / 3;
    return run;
}

// 8 populated bins of the 12 across the free width (grain centres cannot reach the
// outer two on each side), with the fit of a real run.
ga::VelocityProfile profile_section() {
    const double lo = 0.01 / 3, bin = (0.05 - 0.02 / 3) / 12;
    ga::VelocityProfile p;
    for (int b = 2; b < 10; ++b) {
        p.y_centre_m.push_back(lo + (b + 0.5) * bin);
        p.v_mean_m_s.push_back(1.15);
        p.v_error_m_s.push_back(0.01);
    }
    p.a = 1.1992065;
    p.b = -0.0005001;
    p.c = -0.1742732;
    p.constant_m_s = 1.1677782;
    return p;
}

// Linear interpolation of a series at x.
double at(const render::ChartSeries& s, double x) {
    for (std::size_t i = 1; i < s.x.size(); ++i) {
        if (s.x[i] >= x) {
            const double f = (x - s.x[i - 1]) / (s.x[i] - s.x[i - 1]);
            return s.y[i - 1] + f * (s.y[i] - s.y[i - 1]);
        }
    }
    return s.y.back();
}

TEST(VelocityProfileChart, DrawsTheFittedParabolaOverTheFreeWidth) {
    const ga::VelocityProfile v = profile_section();
    const render::Chart c = velocity_profile_chart(v, run_section());
    ASSERT_EQ(c.series.size(), 3u);
    const render::ChartSeries& bins = c.series[0];
    const render::ChartSeries& parabola = c.series[1];
    // x = distance from the lower wall's inner surface (y = R/3) in units of R.
    const double first_y = v.y_centre_m[0];
    EXPECT_NEAR(bins.x.front(), (first_y - 0.01 / 3) / 0.01, 1e-9);  // 0.903, not 0.18
    EXPECT_NEAR(parabola.x.front(), 0.0, 1e-9);
    EXPECT_NEAR(parabola.x.back(), (0.05 - 0.02 / 3) / 0.01, 1e-9);  // 4.33 R
    // At the first bin the curve is the fit: s = (y - D/2) / (free/2) = -0.583.
    const double s = (first_y - 0.025) / (0.5 * (0.05 - 0.02 / 3));
    const double fit = 1.1992065 - 0.0005001 * s - 0.1742732 * s * s;
    EXPECT_NEAR(fit, 1.1404, 1e-3);
    EXPECT_NEAR(at(parabola, bins.x.front()), fit, 2e-4);  // drawn as 1.066 before
    EXPECT_NE(c.x_label.find("inner surface"), std::string::npos);
}

TEST(VelocityProfileChart, RefusesARunSectionWithoutTheWidths) {
    EXPECT_THROW(velocity_profile_chart(profile_section(), AnalysedRun{}), std::invalid_argument);
}

TEST(DistanceChart, ABootstrapPOfZeroReadsBelowOneOverB) {
    ga::PowerLawGof gof;
    gof.n_bootstrap = 1000;
    EXPECT_EQ(bootstrap_p_text(gof), "p < 1/B = 0.001 (B = 1000)");
    gof.p_value = 0.42;
    EXPECT_EQ(bootstrap_p_text(gof), "p = 0.42");
    DistanceSet d;
    d.n = 300;
    d.log_histogram = ga::LogHistogram{{0.05, 0.15, 0.3}, {0.1, 0.2}, {}, {1.0, 0.5}};
    ga::PowerLawAnalysis fit;
    fit.power_law.xmin = 0.1;
    fit.power_law.alpha = 2.5;
    fit.power_law.n_tail = 100;
    fit.power_law.n_total = 300;
    fit.truncated_power_law.alpha = 2.4;
    fit.truncated_power_law.xmax = 1.0;
    fit.exponential.rate = 3.0;
    fit.lognormal.mu = -1.0;
    fit.lognormal.sigma = 0.5;
    fit.goodness_of_fit.p_value = 0.0;
    fit.goodness_of_fit.n_bootstrap = 500;
    fit.vs_exponential.favoured = "power_law";
    fit.vs_lognormal.favoured = "lognormal";
    fit.verdict = "rejected";
    d.fit = fit;
    const render::Chart c = distance_chart(d, "t");
    ASSERT_FALSE(c.notes.empty());
    EXPECT_NE(c.notes[0].find("p < 1/B = 0.002 (B = 500)"), std::string::npos) << c.notes[0];
    EXPECT_EQ(c.notes[0].find("p = 0"), std::string::npos) << c.notes[0];
    EXPECT_NE(c.notes[1].find("vs exponential: power law, vs log-normal: log-normal"),
              std::string::npos)
        << c.notes[1];
}

TEST(SpatialSpectrumChart, AxisIsInCyclesPerMetre) {
    ga::SpatialSpectrum s;
    s.wavenumber_per_m = {0.0, 0.15, 0.30, 0.45};
    s.power = {0.0, 1e-3, 2e-3, 5e-4};
    s.pipe_length_m = 6.66;
    s.peak_mode = 2;
    s.peak_wavelength_m = 3.33;
    const render::Chart c = spatial_spectrum_chart(s);
    EXPECT_NE(c.x_label.find("cycles per m"), std::string::npos) << c.x_label;
    ASSERT_EQ(c.markers.size(), 1u);
    EXPECT_NEAR(c.markers[0].x, 1.0 / 3.33, 1e-9);  // 1 / lambda of the peak
    EXPECT_EQ(c.series[0].x.front(), 0.15);         // the mean (mode 0) is left out
}

TEST(MovingFrame, FollowsTheDenseBandsWhenTheAnalysisMeasuredTheirSpeed) {
    PlugsSection plugs;
    plugs.velocity.com_m_s = 1.13;
    plugs.velocity.pattern_m_s.median = 1.74;
    AnalysisReport a;
    a.plugs = plugs;
    const MovingFrameChoice f = moving_frame_for(&a);
    ASSERT_TRUE(f.speed_m_s.has_value());
    EXPECT_DOUBLE_EQ(*f.speed_m_s, 1.74);
    EXPECT_NE(f.title.find("1.74 m/s"), std::string::npos) << f.title;
    EXPECT_NE(f.title.find("dense bands"), std::string::npos) << f.title;
    EXPECT_NE(f.subtitle.find("1.13 m/s"), std::string::npos) << f.subtitle;
}

TEST(MovingFrame, FallsBackToTheCentreOfMassAndSaysWhy) {
    const MovingFrameChoice none = moving_frame_for(nullptr);
    EXPECT_FALSE(none.speed_m_s.has_value());
    EXPECT_NE(none.title.find("centre of mass"), std::string::npos);
    EXPECT_NE(none.subtitle.find("without the analysis"), std::string::npos);
    AnalysisReport unavailable;
    unavailable.plugs = Section<PlugsSection>::unavailable("too short");
    const MovingFrameChoice without = moving_frame_for(&unavailable);
    EXPECT_FALSE(without.speed_m_s.has_value());
    EXPECT_NE(without.subtitle.find("no speed of the dense bands"), std::string::npos);
}

}  // namespace
}  // namespace granpipe
