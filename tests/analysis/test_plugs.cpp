// Plug detection on hand-made periodic profiles and tracking of advected, merging plugs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/plug_tracking.hpp"
#include "analysis/plugs.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"
#include "observe/density_field.hpp"
#include "scenario/config.hpp"
#include "setup/system_builder.hpp"

namespace ga = granpipe::analysis;

namespace {

constexpr double kW = 0.01;  // bin width, m
constexpr std::size_t kNb = 100;
constexpr double kL = kW * kNb;

/// Profile with dense (0.8) runs [start, start + len) (periodic), dilute (0.2) elsewhere.
std::vector<double> profile(const std::vector<std::pair<int, int>>& runs) {
    std::vector<double> phi(kNb, 0.2);
    for (auto [start, len] : runs)
        for (int i = 0; i < len; ++i)
            phi[static_cast<std::size_t>(((start + i) % static_cast<int>(kNb) + kNb) % kNb)] = 0.8;
    return phi;
}

}  // namespace

TEST(Plugs, ThreePlugsOneAcrossTheSeam) {
    const auto phi = profile({{10, 6}, {40, 10}, {95, 10}});  // last covers bins 95..99, 0..4
    ga::PlugParams p;
    p.pipe_width_m = 0.05;
    p.grain_radius_m = 0.001;
    const auto plugs = ga::find_plugs(phi, kW, p);
    ASSERT_EQ(plugs.size(), 3u);
    // Sorted by centre: the seam plug (centre 0.0 m) first.
    EXPECT_NEAR(ga::minimal_image(plugs[0].centre_m, kL), 0.0, 1e-12);
    EXPECT_EQ(plugs[0].n_bins, 10u);
    EXPECT_EQ(plugs[0].first_bin, 95u);
    EXPECT_NEAR(plugs[1].centre_m, 0.13, 1e-12);
    EXPECT_NEAR(plugs[1].length_m, 0.06, 1e-12);
    EXPECT_NEAR(plugs[2].centre_m, 0.45, 1e-12);
    EXPECT_NEAR(plugs[2].line_density_m, 10 * 0.8 * kW, 1e-12);
    EXPECT_NEAR(plugs[2].area_m2, 10 * 0.8 * kW * 0.05, 1e-12);
    EXPECT_NEAR(plugs[2].grains, plugs[2].area_m2 / (std::numbers::pi * 1e-6), 1e-9);
    const auto d = ga::plug_distances(plugs, kL);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_NEAR(d[0], 0.13, 1e-12);
    EXPECT_NEAR(d[1], 0.32, 1e-12);
    EXPECT_NEAR(d[2], 0.55, 1e-12);
}

TEST(Plugs, ShortGapsMergedShortRunsDropped) {
    auto phi = profile({{10, 5}, {16, 5}, {50, 1}});  // gap of one bin at 15; lone bin at 50
    const auto plugs = ga::find_plugs(phi, kW);
    ASSERT_EQ(plugs.size(), 1u);
    EXPECT_EQ(plugs[0].n_bins, 11u);
    ga::PlugParams strict;
    strict.merge_gap_bins = 0;
    EXPECT_EQ(ga::find_plugs(phi, kW, strict).size(), 2u);
    // Seam gap: runs at 98..99 and 1..3 separated by one bin (0) join across the seam.
    const auto seam = ga::find_plugs(profile({{98, 2}, {1, 3}}), kW);
    ASSERT_EQ(seam.size(), 1u);
    EXPECT_EQ(seam[0].n_bins, 6u);
    EXPECT_TRUE(ga::find_plugs(std::vector<double>(kNb, 0.1), kW).empty());
    EXPECT_EQ(ga::find_plugs(std::vector<double>(kNb, 0.9), kW).size(), 1u);
}

TEST(Plugs, DensePackingOfTheDefaultChannelIsTwoTouchingLanes) {
    // Free width 5R - 2R/3 = 13R/3 holds two lanes; two grains per 2R of pipe:
    // phi_max = 2 pi R^2 / (2R 13R/3) = 3 pi / 13.
    const double R = 0.01;
    EXPECT_NEAR(ga::dense_packing_fraction(13.0 * R / 3.0, R, R * R), 3.0 * std::numbers::pi / 13.0,
                1e-12);
    EXPECT_NEAR(3.0 * std::numbers::pi / 13.0, 0.725, 5e-4);
    // One lane below 4R, three from 6R.
    EXPECT_NEAR(ga::dense_packing_fraction(3.9 * R, R, R * R), std::numbers::pi / 7.8, 1e-12);
    EXPECT_NEAR(ga::dense_packing_fraction(6.0 * R, R, R * R), 3.0 * std::numbers::pi / 12.0,
                1e-12);
    EXPECT_THROW(ga::dense_packing_fraction(1.5 * R, R, R * R), granpipe::InputError);
    const ga::PlugParams p = ga::dense_plug_params(13.0 * R / 3.0, R, R * R, 2.0 * R);
    EXPECT_NEAR(p.threshold, 0.95 * 3.0 * std::numbers::pi / 13.0, 1e-12);
    EXPECT_EQ(p.min_bins, 3u);  // three diameters in bins of one diameter
}

TEST(Plugs, HomogeneousInitialLatticeHasNoPlugs) {
    // The default scenario's initial state: 600 grains spread evenly in two lanes, mean
    // area fraction 0.653 = 0.9 phi_max. A threshold of 0.65 makes every bin above that
    // mean a "plug" (64 of them); the dense-packing criterion finds none.
    const granpipe::Config c;
    const granpipe::Particles particles = granpipe::generate_particles(c);
    const double free_width = c.pipe.width_m - 2.0 * c.pipe.wall_radius_m;
    const auto bins =
        granpipe::make_density_bins(c.pipe.length_m, c.output.density_bin_m, free_width);
    std::vector<double> phi;
    granpipe::area_fraction(particles, bins, phi);
    EXPECT_NEAR(ga::mean(phi), 0.653, 1e-3);
    const double R = c.grains.radius_m;
    const ga::PlugParams dense = ga::dense_plug_params(free_width, R, R * R, bins.bin_width());
    EXPECT_TRUE(ga::find_plugs(phi, bins.bin_width(), dense).empty());
    ga::PlugParams above_average;
    above_average.threshold = 0.65;
    above_average.min_bins = 2;
    EXPECT_EQ(ga::find_plugs(phi, bins.bin_width(), above_average).size(), 64u);
    // A real plug, 30 bins at two touching lanes, is found.
    for (std::size_t b = 100; b < 130; ++b) phi[b] = 0.72;
    const auto found = ga::find_plugs(phi, bins.bin_width(), dense);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].n_bins, 30u);
}

TEST(PlugTracking, AdvectedPlugsAcrossSeamAndMerge) {
    // Plug A (fast, 3 bins/sample) catches plug B (1 bin/sample); both cross the seam.
    std::vector<ga::PlugSample> samples;
    std::vector<double> xcom;
    const double dt = 0.1;
    for (int k = 0; k < 30; ++k) {
        int a = 60 + 3 * k, b = 80 + k;
        std::vector<std::pair<int, int>> runs;
        if (a + 5 < b) {
            runs = {{a, 5}, {b, 6}};  // B heavier: its track survives the merge
        } else {
            runs = {{b - 5, 11}};  // merged into one plug moving with B
        }
        ga::PlugSample s;
        s.step = 1000 * k;
        s.time_s = dt * k;
        s.plugs = ga::find_plugs(profile(runs), kW);
        samples.push_back(s);
        xcom.push_back(std::fmod(0.3 + 0.05 * dt * k, kL));
    }
    const auto tr = ga::track_plugs(samples, kL, xcom);
    EXPECT_EQ(tr.n_merges, 1u);
    EXPECT_EQ(tr.n_splits, 0u);
    ASSERT_EQ(tr.events.size(), 1u);
    EXPECT_EQ(tr.events[0].type, "merge");
    EXPECT_EQ(tr.n_nucleations, 0u);
    EXPECT_EQ(tr.tracks.size(), 2u);
    EXPECT_NEAR(tr.com_velocity_m_s, 0.05, 1e-9);
    // Plug B moves at 1 bin / 0.1 s = 0.1 m/s; its track survives and crosses the seam.
    const auto& surviving = tr.tracks[0].ended_by == "end" ? tr.tracks[0] : tr.tracks[1];
    EXPECT_NEAR(surviving.mean_velocity_m_s, 0.1, 0.02);
    EXPECT_GT(surviving.position_m.back(), kL);  // unwrapped beyond the seam
    EXPECT_GT(tr.plug_velocity_m_s, 0.1 - 1e-9);
    EXPECT_LT(tr.plug_velocity_m_s, 0.3 + 1e-9);
    EXPECT_NEAR(tr.relative_velocity_m_s, tr.plug_velocity_m_s - 0.05, 1e-12);
}

TEST(PlugTracking, OnePlugSplittingIntoTwoIsOneSplit) {
    std::vector<ga::PlugSample> samples;
    for (int k = 0; k < 10; ++k) {
        ga::PlugSample s;
        s.time_s = k;
        s.step = k;
        s.plugs = ga::find_plugs(
            k < 5 ? profile({{40, 12}}) : profile({{39 - (k - 5), 5}, {47 + (k - 5), 5}}), kW);
        samples.push_back(s);
    }
    const auto tr = ga::track_plugs(samples, kL, {}, ga::TrackingParams{0.0, 0.0});
    EXPECT_EQ(tr.n_splits, 1u);
    EXPECT_EQ(tr.n_merges, 0u);
    EXPECT_EQ(tr.tracks.size(), 2u);
}
